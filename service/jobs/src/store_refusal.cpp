#include "graincal/jobs/store_refusal.hpp"

namespace graincal::service {

int storeRefusalExitCode(const db::StoreError& error) {
    if (dynamic_cast<const db::NewerSchemaError*>(&error)) return kExitStoreNewer;
    switch (db::conditionOf(error.sqliteCode())) {
        case db::StoreCondition::corrupt:
            return kExitStoreDamaged;
        case db::StoreCondition::full:
        case db::StoreCondition::readOnly:
        case db::StoreCondition::busy:
        case db::StoreCondition::ioError:
            return kExitStoreUnwritable;
        case db::StoreCondition::ok:
            break;
    }
    return 1;
}

std::string storeRefusalMessage(const db::StoreError& error, const std::string& databasePath) {
    std::string advice;
    switch (storeRefusalExitCode(error)) {
        case kExitStoreNewer:
            advice = "a newer graincal wrote it; open it with that one (nothing was changed)";
            break;
        case kExitStoreDamaged:
            advice =
                "the file is damaged and was not opened (nothing was written to it); "
                "`graincal store check --db " +
                databasePath +
                "` lists the damage; restore a backup (`graincal store backup` makes "
                "them) or recover what is readable with `sqlite3 " +
                databasePath + " .recover`";
            break;
        case kExitStoreUnwritable:
            advice =
                "the file cannot be written now (a full disk, a read-only file, another "
                "process holding its lock); free it and start again";
            break;
        default:
            break;
    }
    return std::string(error.what()) + (advice.empty() ? "" : "\n  " + advice);
}

}  // namespace graincal::service

#include "migrations.hpp"

#include <string>

#include "graincal/store/store.hpp"

namespace graincal::db {
namespace {

void checkNumbering(std::span<const Migration> migrations) {
    for (std::size_t index = 0; index < migrations.size(); ++index) {
        if (migrations[index].version != static_cast<int>(index) + 1) {
            throw StoreError("migration '" + std::string(migrations[index].description) +
                             "' has version " + std::to_string(migrations[index].version) +
                             ", expected " + std::to_string(index + 1));
        }
    }
}

void refuseNewer(int fileVersion, int newestKnown) {
    if (fileVersion > newestKnown) {
        throw NewerSchemaError("the database has schema version " + std::to_string(fileVersion) +
                               ", newer than version " + std::to_string(newestKnown) +
                               ", the newest this graincal knows; open it with a newer graincal");
    }
}

}  // namespace

void refuseNewerSchema(sqlite::Connection& connection, std::span<const Migration> migrations) {
    refuseNewer(schemaVersion(connection), static_cast<int>(migrations.size()));
}

int schemaVersion(sqlite::Connection& connection) {
    return std::stoi(sqlite::pragmaValue(connection, "user_version"));
}

void applyMigrations(sqlite::Connection& connection, std::span<const Migration> migrations) {
    checkNumbering(migrations);
    const int newestKnown = static_cast<int>(migrations.size());
    refuseNewer(schemaVersion(connection), newestKnown);
    for (const Migration& migration : migrations) {
        if (schemaVersion(connection) >= migration.version) continue;
        sqlite::Transaction transaction(connection, sqlite::Transaction::Mode::write);
        // Read again under the write lock: another process may have migrated meanwhile.
        const int current = schemaVersion(connection);
        refuseNewer(current, newestKnown);
        if (current >= migration.version) continue;
        try {
            connection.executeScript(migration.sql);
            // PRAGMA takes no bound parameters; the number comes from the code, not from input.
            const std::string setVersion =
                "PRAGMA user_version = " + std::to_string(migration.version);
            connection.executeScript(setVersion.c_str());
            transaction.commit();
        } catch (const StoreError& error) {
            throw StoreError("applying migration " + std::to_string(migration.version) + " (" +
                                 migration.description + "): " + error.what(),
                             error.sqliteCode());
        }
    }
}

}  // namespace graincal::db

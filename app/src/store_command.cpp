// graincal store check|backup: the operator's two tools for the SQLite store. Both open the file
// read-only, so they are safe on a damaged file and beside a running server.
//   check  [--db P]            integrity_check, foreign_key_check, the schema version against
//                               the newest this graincal knows, outcomes waiting in the spill
//                               file; exit 0 when sound, 3 damaged, 4 newer (store_refusal.hpp)
//   backup --db P --to Q        SQLite's online backup into a new file Q, checked afterwards

#include "commands.hpp"
#include "graincal/jobs/store_refusal.hpp"
#include "graincal/store/store.hpp"
#include "subcommand.hpp"

#include <iostream>

namespace graincal::cli {
namespace {

struct StoreOptions {
    std::string database = std::string(db::kDefaultDatabasePath);
    std::string to;
};

int check(const StoreOptions& options) {
    const db::StoreCheck check = db::checkStoreFile(options.database);
    std::cout << options.database << ": schema version " << check.schemaVersion
              << " (this graincal "
              << "knows up to " << check.newestKnownVersion << "), "
              << (check.intact ? "integrity ok" : "DAMAGED") << "\n";
    for (const std::string& problem : check.problems)
        std::cout << "  " << problem << "\n";
    if (check.keptOutcomes > 0) {
        std::cout << "  " << check.keptOutcomes
                  << " finished-run outcomes wait in the spill file; the next start records them\n";
    }
    if (!check.intact) return service::kExitStoreDamaged;
    if (check.schemaVersion > check.newestKnownVersion) return service::kExitStoreNewer;
    return 0;
}

int backup(const StoreOptions& options) {
    try {
        const std::int64_t pages = db::backupStore(options.database, options.to);
        std::cout << "backed up " << options.database << " to " << options.to << " (" << pages
                  << " pages, integrity ok)\n";
        return 0;
    } catch (const db::StoreError& error) {
        std::cerr << "graincal store backup: " << error.what() << "\n";
        return service::storeRefusalExitCode(error);
    }
}

}  // namespace

void addStoreCommand(CLI::App& app, int& exitCode) {
    CLI::App* store = app.add_subcommand("store", "Check or back up the SQLite store");
    store->require_subcommand(1);
    const auto checked = addSubcommand<StoreOptions>(
        *store, exitCode, "check",
        "Check the store's integrity and schema version (read-only; safe beside a server)", check);
    checked.command->add_option("--db", checked.options->database, "SQLite database file")
        ->capture_default_str();
    const auto copied = addSubcommand<StoreOptions>(
        *store, exitCode, "backup",
        "Copy the store with SQLite's online backup (a server may keep writing meanwhile)", backup);
    copied.command->add_option("--db", copied.options->database, "SQLite database file")
        ->capture_default_str();
    copied.command->add_option("--to", copied.options->to, "The new file to write")->required();
}

}  // namespace graincal::cli

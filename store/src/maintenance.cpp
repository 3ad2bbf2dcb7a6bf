// The operator's checks and backups: raw read-only connections, so that neither can change a
// file it is asked about, and neither needs the file to be sound enough for Store to open.

#include <sqlite3.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include "graincal/store/store.hpp"
#include "migrations.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

struct Closer {
    void operator()(sqlite3* handle) const { sqlite3_close_v2(handle); }
};
using Handle = std::unique_ptr<sqlite3, Closer>;

std::string message(sqlite3* handle, int code) {
    return std::string(handle ? sqlite3_errmsg(handle) : sqlite3_errstr(code)) + " (SQLite code " +
           std::to_string(code) + ")";
}

Handle openFile(const std::filesystem::path& path, int flags) {
    sqlite3* raw = nullptr;
    const int code = sqlite3_open_v2(path.c_str(), &raw, flags | SQLITE_OPEN_EXRESCODE, nullptr);
    Handle handle(raw);
    if (code != SQLITE_OK) {
        throw StoreError("opening " + path.string() + ": " + message(raw, code), code);
    }
    sqlite3_busy_timeout(raw, 5000);
    return handle;
}

// Every row of a one-column statement; throws with SQLite's code on failure.
std::vector<std::string> rows(sqlite3* handle, const char* sql) {
    sqlite3_stmt* raw = nullptr;
    if (const int code = sqlite3_prepare_v2(handle, sql, -1, &raw, nullptr); code != SQLITE_OK) {
        throw StoreError(
            std::string(sql) + ": " + message(handle, sqlite3_extended_errcode(handle)),
            sqlite3_extended_errcode(handle));
    }
    std::unique_ptr<sqlite3_stmt, int (*)(sqlite3_stmt*)> statement(raw, sqlite3_finalize);
    std::vector<std::string> lines;
    int code = SQLITE_OK;
    while ((code = sqlite3_step(raw)) == SQLITE_ROW) {
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(raw, 0));
        lines.emplace_back(text ? text : "");
    }
    if (code != SQLITE_DONE) {
        throw StoreError(
            std::string(sql) + ": " + message(handle, sqlite3_extended_errcode(handle)),
            sqlite3_extended_errcode(handle));
    }
    return lines;
}

std::int64_t spillLines(const std::filesystem::path& databasePath) {
    std::ifstream in(spillFileOf(databasePath));
    std::int64_t lines = 0;
    for (std::string line; std::getline(in, line);)
        ++lines;
    return lines;
}

}  // namespace

StoreCheck checkStoreFile(const std::filesystem::path& path) {
    StoreCheck check;
    check.newestKnownVersion = static_cast<int>(schemaMigrations().size());
    check.keptOutcomes = spillLines(path);
    if (!std::filesystem::is_regular_file(path)) {
        check.problems.push_back("no such file: " + path.string());
        return check;
    }
    try {
        const Handle handle = openFile(path, SQLITE_OPEN_READONLY);
        check.schemaVersion = std::stoi(rows(handle.get(), "PRAGMA user_version").at(0));
        for (const std::string& line : rows(handle.get(), "PRAGMA integrity_check")) {
            if (line != "ok") check.problems.push_back(line);
        }
        if (!rows(handle.get(), "PRAGMA foreign_key_check").empty()) {
            check.problems.push_back("foreign_key_check found rows pointing at nothing");
        }
    } catch (const StoreError& error) {
        check.problems.push_back(error.what());
    }
    check.intact = check.problems.empty();
    return check;
}

std::int64_t backupStore(const std::filesystem::path& from, const std::filesystem::path& to) {
    if (std::filesystem::exists(to)) {
        throw StoreError("backing up to " + to.string() + ": it exists; give a new file");
    }
    const Handle source = openFile(from, SQLITE_OPEN_READONLY);
    const Handle target = openFile(to, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    sqlite3_backup* backup = sqlite3_backup_init(target.get(), "main", source.get(), "main");
    if (!backup) {
        throw StoreError("backing up " + from.string() + ": " +
                             message(target.get(), sqlite3_extended_errcode(target.get())),
                         sqlite3_extended_errcode(target.get()));
    }
    // A few hundred pages per step, so that a writing server is held up for moments only; a
    // step that finds the source locked waits and goes on.
    int code = SQLITE_OK;
    while ((code = sqlite3_backup_step(backup, 256)) == SQLITE_OK || code == SQLITE_BUSY ||
           code == SQLITE_LOCKED) {
        if (code != SQLITE_OK) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    const std::int64_t pages = sqlite3_backup_pagecount(backup);
    sqlite3_backup_finish(backup);
    if (code != SQLITE_DONE) {
        throw StoreError(
            "backing up " + from.string() + " to " + to.string() + ": " + message(nullptr, code),
            code);
    }
    const std::vector<std::string> verdict = rows(target.get(), "PRAGMA integrity_check");
    if (verdict.size() != 1 || verdict[0] != "ok") {
        throw StoreError("the backup " + to.string() + " fails its integrity check: " +
                             (verdict.empty() ? std::string("no answer") : verdict[0]),
                         SQLITE_CORRUPT);
    }
    return pages;
}

}  // namespace graincal::db

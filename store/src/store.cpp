// Opening the store (directories, connections, pragmas, migrations) and its health checks.

#include <system_error>

#include "migrations.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

// A damaged file is refused before anything writes to it: switching the journal mode or
// migrating would write pages into a file whose structure is already wrong and make an
// operator's recovery (a backup, `.recover`) harder. quick_check reads every page once but skips
// the index cross-checks of integrity_check, so it costs about one read of the file.
void refuseDamaged(sqlite::Connection& writer) {
    sqlite::Statement check(writer, "PRAGMA quick_check");
    std::string problems;
    while (check.step()) {
        const std::string line = check.text(0);
        if (line == "ok") return;
        if (!problems.empty()) problems += "; ";
        problems += line;
    }
    throw StoreError("the database is damaged (quick_check: " + problems + ")", SQLITE_CORRUPT);
}

// The writer sets the file's journal mode; WAL is what lets the readers run beside it.
// synchronous = NORMAL is safe from corruption in WAL mode; a power cut may lose the last
// commits, which costs at most re-running a test.
sqlite::Connection openWriter(const std::filesystem::path& path, const StoreOptions& options) {
    if (path.has_parent_path()) {
        std::error_code error;
        std::filesystem::create_directories(path.parent_path(), error);
        if (error) {
            throw StoreError("creating directory " + path.parent_path().string() + ": " +
                             error.message());
        }
    }
    sqlite::Connection writer(path, sqlite::Connection::Access::readWrite, options.busyTimeout);
    if (options.checkOnOpen) refuseDamaged(writer);
    refuseNewerSchema(writer, schemaMigrations());
    const std::string journalMode = sqlite::pragmaValue(writer, "journal_mode = WAL");
    if (journalMode != "wal") {
        throw StoreError("the database refused WAL mode (journal mode is '" + journalMode + "')");
    }
    writer.executeScript("PRAGMA synchronous = NORMAL");
    applyMigrations(writer, schemaMigrations());
    return writer;
}

ConnectionPool openPool(const std::filesystem::path& path, const StoreOptions& options) {
    try {
        if (!options.specHasher) throw StoreError("the spec hasher is empty");
        return ConnectionPool(openWriter(path, options), path, options.busyTimeout,
                              options.readerConnections, options.busyRetryBudget);
    } catch (const NewerSchemaError& error) {
        throw NewerSchemaError("opening the store " + path.string() + ": " + error.what());
    } catch (const StoreError& error) {
        throw StoreError("opening the store " + path.string() + ": " + error.what(),
                         error.sqliteCode());
    }
}

}  // namespace

std::filesystem::path spillFileOf(const std::filesystem::path& databasePath) {
    return databasePath.string() + ".unrecorded";
}

Store::Impl::Impl(const std::filesystem::path& path, StoreOptions storeOptions)
    : options(std::move(storeOptions)), pool(openPool(path, options)), kept(spillFileOf(path)) {
    kept.load();
    pool.setBeforeWrite([this](sqlite::Connection& writer) {
        if (kept.size() == 0) return;
        const std::optional<StoreError> refused = kept.commit(writer);
        pool.noteWrite(refused ? &*refused : nullptr);
    });
}

Store::Store(std::filesystem::path path, StoreOptions options)
    : impl_(std::make_unique<Impl>(path, std::move(options))) {}

Store::~Store() = default;
Store::Store(Store&&) noexcept = default;
Store& Store::operator=(Store&&) noexcept = default;

JobStatus readStatus(const sqlite::Statement& statement, int column) {
    const std::string name = statement.text(column);
    if (const auto status = parseJobStatus(name)) return *status;
    throw StoreError("unknown status '" + name + "' in the database");
}

void checkPaging(const Paging& paging) {
    if (paging.limit < 0 || paging.offset < 0) {
        throw StoreError("paging needs a non-negative limit and offset, got limit " +
                         std::to_string(paging.limit) + ", offset " +
                         std::to_string(paging.offset));
    }
}

void checkFinishing(std::string_view what, JobStatus status, bool hasPayload,
                    std::string_view payload, bool hasFailureReason) {
    const std::string noun(what);
    if (!isFinished(status)) {
        throw StoreError("a " + noun + " finishes as ok, failed or cancelled, not " +
                         std::string(statusName(status)));
    }
    if (status == JobStatus::ok && !hasPayload) {
        throw StoreError("a " + noun + " finished ok needs " + std::string(payload));
    }
    if (status == JobStatus::failed && !hasFailureReason) {
        throw StoreError("a failed " + noun + " needs a failure reason");
    }
}

bool Store::integrityCheck() {
    return impl_->pool.read("checking integrity", [](sqlite::Connection& connection) {
        sqlite::Statement integrity(connection, "PRAGMA integrity_check");
        if (!integrity.step() || integrity.text(0) != "ok") return false;
        sqlite::Statement foreignKeys(connection, "PRAGMA foreign_key_check");
        return !foreignKeys.step();
    });
}

StoreHealth Store::health() {
    StoreHealth health = impl_->pool.lastWrite();
    health.unrecordedRuns = impl_->kept.size();
    health.spillFile = impl_->kept.spillFile();
    return health;
}

StoreDiagnostics Store::diagnostics() {
    return impl_->pool.write("reading diagnostics", [this](sqlite::Connection& connection) {
        StoreDiagnostics diagnostics;
        diagnostics.journalMode = sqlite::pragmaValue(connection, "journal_mode");
        diagnostics.foreignKeys = sqlite::pragmaValue(connection, "foreign_keys") == "1";
        diagnostics.busyTimeoutMs = std::stoll(sqlite::pragmaValue(connection, "busy_timeout"));
        diagnostics.schemaVersion = schemaVersion(connection);
        diagnostics.readerConnections = impl_->pool.readerCount();
        return diagnostics;
    });
}

}  // namespace graincal::db

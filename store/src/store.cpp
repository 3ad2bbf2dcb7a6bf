// Opening the store (directories, connections, pragmas, migrations) and its health checks.

#include <system_error>

#include "migrations.hpp"
#include "store_impl.hpp"

namespace graincal::db {
namespace {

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
                              options.readerConnections);
    } catch (const StoreError& error) {
        throw StoreError("opening the store " + path.string() + ": " + error.what());
    }
}

}  // namespace

Store::Impl::Impl(const std::filesystem::path& path, StoreOptions storeOptions)
    : options(std::move(storeOptions)), pool(openPool(path, options)) {}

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

bool Store::integrityCheck() {
    return impl_->pool.read("checking integrity", [](sqlite::Connection& connection) {
        sqlite::Statement integrity(connection, "PRAGMA integrity_check");
        if (!integrity.step() || integrity.text(0) != "ok") return false;
        sqlite::Statement foreignKeys(connection, "PRAGMA foreign_key_check");
        return !foreignKeys.step();
    });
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

#include "sqlite.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "graincal/store/store.hpp"

namespace graincal::db::sqlite {
namespace {

std::string describe(sqlite3* handle, int resultCode) {
    std::string message = handle ? sqlite3_errmsg(handle) : sqlite3_errstr(resultCode);
    return message + " (SQLite code " + std::to_string(resultCode) + ")";
}

// The start of a statement is enough to say which query failed.
std::string firstLine(std::string_view sql) {
    constexpr std::size_t kLongest = 72;
    const auto start = sql.find_first_not_of(" \n");
    if (start == std::string_view::npos) return {};
    sql.remove_prefix(start);
    sql = sql.substr(0, sql.find('\n'));
    return sql.size() <= kLongest ? std::string(sql) : std::string(sql.substr(0, kLongest)) + "...";
}

}  // namespace

Connection::Connection(const std::filesystem::path& path, Access access,
                       std::chrono::milliseconds busyTimeout) {
    // NOMUTEX: each connection is used by one thread at a time, which the store guarantees.
    const int flags =
        SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX | SQLITE_OPEN_EXRESCODE;
    const int resultCode = sqlite3_open_v2(path.c_str(), &handle_, flags, nullptr);
    if (resultCode != SQLITE_OK) {
        const std::string message = describe(handle_, resultCode);
        sqlite3_close_v2(handle_);
        handle_ = nullptr;
        throw StoreError("opening " + path.string() + ": " + message, resultCode);
    }
    try {
        const auto timeout = std::min<std::chrono::milliseconds::rep>(
            busyTimeout.count(), std::numeric_limits<int>::max());
        if (sqlite3_busy_timeout(handle_, static_cast<int>(timeout)) != SQLITE_OK) {
            fail("setting the busy timeout");
        }
        executeScript("PRAGMA foreign_keys = ON");
        if (access == Access::queryOnly) executeScript("PRAGMA query_only = ON");
    } catch (...) {
        sqlite3_close_v2(handle_);
        throw;
    }
}

Connection::~Connection() {
    sqlite3_close_v2(handle_);
}

Connection::Connection(Connection&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)) {}

void Connection::executeScript(const char* sql) {
    if (sqlite3_exec(handle_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) {
        fail("running '" + firstLine(sql) + "'");
    }
}

std::int64_t Connection::changes() const {
    return sqlite3_changes64(handle_);
}

void Connection::fail(std::string_view doing) const {
    const int code = sqlite3_extended_errcode(handle_);
    throw StoreError(std::string(doing) + ": " + describe(handle_, code), code);
}

Statement::Statement(Connection& connection, std::string_view sql) : connection_(connection) {
    const int resultCode = sqlite3_prepare_v3(
        connection_.handle(), sql.data(), static_cast<int>(sql.size()), 0, &statement_, nullptr);
    if (resultCode != SQLITE_OK) {
        connection_.fail("preparing '" + firstLine(sql) + "'");
    }
}

Statement::~Statement() {
    sqlite3_finalize(statement_);
}

void Statement::checkBind(int resultCode) {
    if (resultCode != SQLITE_OK) {
        connection_.fail("binding a parameter of '" + firstLine(sqlite3_sql(statement_)) + "'");
    }
}

Statement& Statement::bindInteger(int index, std::int64_t value) {
    checkBind(sqlite3_bind_int64(statement_, index, value));
    return *this;
}

Statement& Statement::bindReal(int index, double value) {
    checkBind(sqlite3_bind_double(statement_, index, value));
    return *this;
}

// An empty view may have a null data pointer, which SQLite would bind as NULL; bind "" instead.
Statement& Statement::bindText(int index, std::string_view value) {
    const char* data = value.data() ? value.data() : "";
    checkBind(
        sqlite3_bind_text64(statement_, index, data, value.size(), SQLITE_TRANSIENT, SQLITE_UTF8));
    return *this;
}

Statement& Statement::bindBlob(int index, std::string_view bytes) {
    if (bytes.empty()) {
        checkBind(sqlite3_bind_zeroblob(statement_, index, 0));
    } else {
        checkBind(
            sqlite3_bind_blob64(statement_, index, bytes.data(), bytes.size(), SQLITE_TRANSIENT));
    }
    return *this;
}

Statement& Statement::bindNull(int index) {
    checkBind(sqlite3_bind_null(statement_, index));
    return *this;
}

Statement& Statement::bindOptionalText(int index, const std::optional<std::string>& value) {
    return value ? bindText(index, *value) : bindNull(index);
}

Statement& Statement::bindOptionalInteger(int index, std::optional<std::int64_t> value) {
    return value ? bindInteger(index, *value) : bindNull(index);
}

Statement& Statement::bindOptionalReal(int index, std::optional<double> value) {
    return value ? bindReal(index, *value) : bindNull(index);
}

bool Statement::step() {
    const int resultCode = sqlite3_step(statement_);
    if (resultCode == SQLITE_ROW) return true;
    if (resultCode == SQLITE_DONE) return false;
    connection_.fail("running '" + firstLine(sqlite3_sql(statement_)) + "'");
}

void Statement::run() {
    while (step()) {
    }
}

void Statement::reset() {
    sqlite3_reset(statement_);
}

std::int64_t Statement::integer(int column) const {
    return sqlite3_column_int64(statement_, column);
}

double Statement::real(int column) const {
    return sqlite3_column_double(statement_, column);
}

std::string Statement::text(int column) const {
    const auto* data = reinterpret_cast<const char*>(sqlite3_column_text(statement_, column));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(statement_, column));
    return data ? std::string(data, size) : std::string();
}

std::string Statement::blob(int column) const {
    const auto* data = static_cast<const char*>(sqlite3_column_blob(statement_, column));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(statement_, column));
    return data ? std::string(data, size) : std::string();
}

bool Statement::isNull(int column) const {
    return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

std::optional<std::string> Statement::optionalText(int column) const {
    if (isNull(column)) return std::nullopt;
    return text(column);
}

std::optional<std::int64_t> Statement::optionalInteger(int column) const {
    if (isNull(column)) return std::nullopt;
    return integer(column);
}

std::optional<double> Statement::optionalReal(int column) const {
    if (isNull(column)) return std::nullopt;
    return real(column);
}

Transaction::Transaction(Connection& connection, Mode mode) : connection_(connection) {
    connection_.executeScript(mode == Mode::write ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED");
}

Transaction::~Transaction() {
    if (open_) sqlite3_exec(connection_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
    connection_.executeScript("COMMIT");
    open_ = false;
}

std::string pragmaValue(Connection& connection, std::string_view pragma) {
    Statement statement(connection, "PRAGMA " + std::string(pragma));
    if (!statement.step()) connection.fail("reading PRAGMA " + std::string(pragma));
    return statement.text(0);
}

}  // namespace graincal::db::sqlite

#pragma once
// Thin RAII wrappers over the SQLite C API: a connection, a prepared statement with bound
// parameters, and a transaction that rolls back unless committed. They exist so that every
// query in the store is prepared with bound values, no result code is ignored, and a failure
// throws StoreError carrying SQLite's own message and the statement it came from.

#include <sqlite3.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace graincal::db::sqlite {

class Connection {
  public:
    // queryOnly connections refuse writes (PRAGMA query_only); they serve the read pool.
    enum class Access { readWrite, queryOnly };

    Connection(const std::filesystem::path& path, Access access,
               std::chrono::milliseconds busyTimeout);
    ~Connection();
    Connection(Connection&& other) noexcept;
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;
    Connection& operator=(Connection&&) = delete;

    sqlite3* handle() const { return handle_; }
    // For SQL written in the code (migrations, pragmas): may hold several statements, binds
    // nothing, and must never contain input.
    void executeScript(const char* sql);
    std::int64_t changes() const;
    [[noreturn]] void fail(std::string_view doing) const;

  private:
    sqlite3* handle_ = nullptr;
};

class Statement {
  public:
    Statement(Connection& connection, std::string_view sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    // Parameters are numbered from 1 (?1, ?2, ...); values are copied into the statement.
    Statement& bindInteger(int index, std::int64_t value);
    Statement& bindReal(int index, double value);
    Statement& bindText(int index, std::string_view value);
    Statement& bindBlob(int index, std::string_view bytes);
    Statement& bindNull(int index);
    Statement& bindOptionalText(int index, const std::optional<std::string>& value);
    Statement& bindOptionalInteger(int index, std::optional<std::int64_t> value);
    Statement& bindOptionalReal(int index, std::optional<double> value);

    // True while a row is available; false once the statement is done.
    bool step();
    // Steps a statement that returns no rows to completion.
    void run();
    // Makes the statement ready to run again; bindings stay until rebound.
    void reset();

    std::int64_t integer(int column) const;
    double real(int column) const;
    std::string text(int column) const;
    std::string blob(int column) const;
    std::optional<std::string> optionalText(int column) const;
    std::optional<std::int64_t> optionalInteger(int column) const;
    std::optional<double> optionalReal(int column) const;

  private:
    void checkBind(int resultCode);
    bool isNull(int column) const;

    Connection& connection_;
    sqlite3_stmt* statement_ = nullptr;
};

class Transaction {
  public:
    // read: BEGIN DEFERRED, a consistent snapshot for several queries. write: BEGIN IMMEDIATE,
    // takes the write lock up front so the transaction never fails half-way on a busy lock.
    enum class Mode { read, write };

    Transaction(Connection& connection, Mode mode);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;

    void commit();

  private:
    Connection& connection_;
    bool open_ = true;
};

// The text a single-row, single-column PRAGMA returns, e.g. pragmaValue(c, "journal_mode").
std::string pragmaValue(Connection& connection, std::string_view pragma);

}  // namespace graincal::db::sqlite

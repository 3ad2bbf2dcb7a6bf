#pragma once
// What a Store holds behind its public header; shared by the files that implement it, one file
// per kind of record.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "connection_pool.hpp"
#include "graincal/store/store.hpp"
#include "kept_outcomes.hpp"

namespace graincal::db {

struct Store::Impl {
    Impl(const std::filesystem::path& path, StoreOptions options);

    StoreOptions options;
    ConnectionPool pool;
    KeptOutcomes kept;
};

// Where the outcomes the database refused are kept (kept_outcomes.hpp): beside the database.
std::filesystem::path spillFileOf(const std::filesystem::path& databasePath);

// Reads a status column, which the schema's CHECK keeps to the five known names.
JobStatus readStatus(const sqlite::Statement& statement, int column);

// Refuses a negative limit or offset.
void checkPaging(const Paging& paging);

// Refuses what a `what` ("run", "calibration") may not finish with: a status that is not a
// finished one, ok without its `payload` ("a result", "an answer"), failed without a reason.
void checkFinishing(std::string_view what, JobStatus status, bool hasPayload,
                    std::string_view payload, bool hasFailureReason);

// The row `sql` selects with ?1 bound to `id`, read by `read`; nullopt when there is none.
template <class Read>
auto selectById(sqlite::Connection& connection, const std::string& sql, std::int64_t id, Read read)
    -> std::optional<decltype(read(std::declval<sqlite::Statement&>()))> {
    sqlite::Statement statement(connection, sql);
    statement.bindInteger(1, id);
    if (!statement.step()) return std::nullopt;
    return read(statement);
}

// A page: the rows the bound statement `rows` selects, read by `read`, and the total that the
// bound COUNT(*) `count` gives.
template <class Read>
auto readPage(sqlite::Statement& rows, Read read, sqlite::Statement& count) {
    Page<decltype(read(rows))> page;
    while (rows.step())
        page.items.push_back(read(rows));
    count.step();
    page.total = count.integer(0);
    return page;
}

}  // namespace graincal::db

#pragma once
// What a Store holds behind its public header; shared by the files that implement it, one file
// per kind of record.

#include <filesystem>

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

}  // namespace graincal::db

#pragma once
// Schema versioning. The schema's version is SQLite's `PRAGMA user_version` (0 for a new file),
// which lives in the database header and is changed inside the migration's own transaction, so
// a migration either lands completely, version number included, or not at all. Migrations are
// ordered SQL written in the code, numbered 1, 2, 3, ...; a new schema change is a new entry at
// the end of schemaMigrations(), never an edit of an applied one.

#include <span>

#include "sqlite.hpp"

namespace graincal::db {

struct Migration {
    int version;
    const char* description;
    const char* sql;
};

// The store's migrations, oldest first.
std::span<const Migration> schemaMigrations();

int schemaVersion(sqlite::Connection& connection);
// Throws NewerSchemaError when the file's version is past the newest of `migrations`.
void refuseNewerSchema(sqlite::Connection& connection, std::span<const Migration> migrations);

// Applies, each in its own write transaction, the migrations newer than the file's version.
// Throws StoreError if the file's version is newer than the newest migration given (a newer
// graincal wrote it) or if the list is not numbered 1, 2, 3, ...
void applyMigrations(sqlite::Connection& connection, std::span<const Migration> migrations);

}  // namespace graincal::db

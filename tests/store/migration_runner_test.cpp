// The migration runner on its own: migrations apply in order, each in its own transaction, so
// a failing one leaves the file at the version before it with nothing of it applied.

#include <gtest/gtest.h>

#include "migrations.hpp"
#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

class MigrationRunner : public ::testing::Test {
  protected:
    sqlite::Connection open() {
        return sqlite::Connection(directory_.path() / "migrations.sqlite",
                                  sqlite::Connection::Access::readWrite,
                                  std::chrono::milliseconds(1000));
    }
    std::string query(const std::string& sql) {
        return querySqlite(directory_.path() / "migrations.sqlite", sql);
    }

  private:
    TemporaryDirectory directory_;
};

constexpr Migration kCreateSpecimens{1, "specimens", "CREATE TABLE specimens (id INTEGER)"};
constexpr Migration kCreateSieves{2, "sieves", "CREATE TABLE sieves (id INTEGER)"};
constexpr Migration kBrokenThird{
    3, "broken", "CREATE TABLE grains (id INTEGER); INSERT INTO nowhere VALUES (1)"};
constexpr Migration kGoodThird{3, "grains", "CREATE TABLE grains (id INTEGER)"};

TEST_F(MigrationRunner, AppliesEveryMigrationInOrder) {
    auto connection = open();
    const Migration migrations[] = {kCreateSpecimens, kCreateSieves, kGoodThird};
    applyMigrations(connection, migrations);

    EXPECT_EQ(schemaVersion(connection), 3);
    EXPECT_EQ(query("SELECT count(*) FROM sqlite_schema WHERE type = 'table'"), "3");
}

TEST_F(MigrationRunner, FailingMigrationLeavesThePreviousVersionIntact) {
    auto connection = open();
    const Migration broken[] = {kCreateSpecimens, kCreateSieves, kBrokenThird};

    EXPECT_THROW(applyMigrations(connection, broken), StoreError);
    EXPECT_EQ(schemaVersion(connection), 2);
    EXPECT_EQ(query("SELECT count(*) FROM sqlite_schema WHERE name = 'grains'"), "0");

    const Migration fixed[] = {kCreateSpecimens, kCreateSieves, kGoodThird};
    applyMigrations(connection, fixed);
    EXPECT_EQ(schemaVersion(connection), 3);
}

TEST_F(MigrationRunner, AppliedMigrationsAreNotRunAgain) {
    auto connection = open();
    const Migration first[] = {kCreateSpecimens};
    applyMigrations(connection, first);
    // Running the CREATE TABLE again would fail, so success means it was skipped.
    const Migration both[] = {kCreateSpecimens, kCreateSieves};
    applyMigrations(connection, both);

    EXPECT_EQ(schemaVersion(connection), 2);
}

TEST_F(MigrationRunner, GapInNumberingIsRefused) {
    auto connection = open();
    const Migration gap[] = {kCreateSpecimens, kGoodThird};

    EXPECT_THROW(applyMigrations(connection, gap), StoreError);
    EXPECT_EQ(schemaVersion(connection), 0);
}

}  // namespace
}  // namespace graincal::db::testing

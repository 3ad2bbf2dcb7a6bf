// Opening a store: the file and its directories appear, the schema is migrated once, the
// connection settings the design depends on are really in force, and a file from a newer
// graincal is refused.

#include <string>

#include "migrations.hpp"
#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using StoreOpening = StoreTest;

TEST_F(StoreOpening, FreshFileIsCreatedWithItsDirectoriesAndMigratedToTheLatestSchema) {
    const TemporaryDirectory directory;
    const auto path = directory.path() / "nested" / "deeper" / "graincal.sqlite";
    Store store(path);

    EXPECT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(store.diagnostics().schemaVersion, static_cast<int>(schemaMigrations().size()));
    for (const std::string table : {"packings", "runs", "run_curves", "sweeps", "sweep_runs",
                                    "correlations", "calibrations"}) {
        EXPECT_EQ(querySqlite(path,
                              "SELECT count(*) FROM sqlite_schema WHERE type = 'table' "
                              "AND name = '" +
                                  table + "'"),
                  "1")
            << table;
    }
}

TEST_F(StoreOpening, ReopeningAnExistingFileKeepsItsDataAndVersion) {
    std::int64_t runId = 0;
    {
        Store store = openStore();
        runId = completeRun(store, triaxialRun(100));
    }
    Store reopened = openStore();

    EXPECT_EQ(reopened.diagnostics().schemaVersion, static_cast<int>(schemaMigrations().size()));
    const auto run = reopened.getRun(runId);
    ASSERT_TRUE(run);
    EXPECT_EQ(run->status, JobStatus::ok);
}

TEST_F(StoreOpening, WalForeignKeysAndBusyTimeoutAreInForce) {
    StoreOptions options;
    options.busyTimeout = std::chrono::milliseconds(1234);
    options.readerConnections = 2;
    Store store = openStore(options);

    const StoreDiagnostics diagnostics = store.diagnostics();
    EXPECT_EQ(diagnostics.journalMode, "wal");
    EXPECT_TRUE(diagnostics.foreignKeys);
    EXPECT_EQ(diagnostics.busyTimeoutMs, 1234);
    EXPECT_EQ(diagnostics.readerConnections, 2);
    EXPECT_EQ(querySqlite(databasePath(), "PRAGMA journal_mode"), "wal");
}

TEST_F(StoreOpening, ForeignKeysRefuseACorrelationOfAnUnknownSweep) {
    Store store = openStore();
    Correlation orphan{"friction_from_void_ratio", "linear", "{}", 0.9, "{}", 999};

    EXPECT_THROW(store.putCorrelations({orphan}), StoreError);
    EXPECT_TRUE(store.listCorrelations().empty());
}

TEST_F(StoreOpening, NewerSchemaVersionIsRefusedWithAClearMessage) {
    { Store store = openStore(); }
    querySqlite(databasePath(), "PRAGMA user_version = 99");

    try {
        Store store = openStore();
        FAIL() << "a database from a newer graincal was opened";
    } catch (const StoreError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("schema version 99"), std::string::npos) << message;
        EXPECT_NE(message.find("newer"), std::string::npos) << message;
        EXPECT_NE(message.find(databasePath().string()), std::string::npos) << message;
    }
    EXPECT_EQ(querySqlite(databasePath(), "PRAGMA user_version"), "99");
}

TEST_F(StoreOpening, IntegrityCheckIsOkOnAFreshAndAUsedFile) {
    Store store = openStore();
    EXPECT_TRUE(store.integrityCheck());

    completeRun(store, triaxialRun(200));
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(StoreOpening, NoReaderConnectionsIsRefused) {
    StoreOptions options;
    options.readerConnections = 0;
    EXPECT_THROW(openStore(options), StoreError);
}

}  // namespace
}  // namespace graincal::db::testing

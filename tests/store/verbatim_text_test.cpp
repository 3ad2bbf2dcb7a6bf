// Every value reaches SQLite as a bound parameter, so text that looks like SQL, quotes, NUL
// bytes and non-ASCII characters are stored and read back exactly and execute nothing.

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using VerbatimText = StoreTest;

const std::string kInjection = "'; DROP TABLE runs; --";

TEST_F(VerbatimText, SqlLookingRunFieldsRoundTripAndExecuteNothing) {
    Store store = openStore();
    const RunRequest request{R"({"name":"'; DROP TABLE runs; --","note":"\"quoted\" π ≈ 3.14"})",
                             kInjection, kInjection, kInjection};
    const auto run = store.submitRun(request).run;
    store.claimNextRun();
    store.updateRunProgress(run.id, 5, kInjection);
    RunOutcome failure;
    failure.status = JobStatus::failed;
    failure.failureReason = kInjection + std::string("\0tail", 5);
    store.finishRun(run.id, failure);

    const auto stored = store.getRun(run.id);
    ASSERT_TRUE(stored);
    EXPECT_EQ(stored->specJson, request.specJson);
    EXPECT_EQ(stored->engineVersion, kInjection);
    EXPECT_EQ(stored->kind, kInjection);
    EXPECT_EQ(stored->interpretationVersion, kInjection);
    EXPECT_EQ(stored->phase, kInjection);
    EXPECT_EQ(stored->failureReason, failure.failureReason);
    EXPECT_EQ(store.listRuns({std::nullopt, kInjection, {}}).total, 1);
    EXPECT_EQ(querySqlite(databasePath(), "SELECT count(*) FROM runs"), "1");
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(VerbatimText, SqlLookingKeysAndNamesRoundTrip) {
    Store store = openStore();
    store.putPacking({kInjection, "1.0.0", "{}", kInjection, 1, 0.4, 4});
    const auto sweepId = store.createSweep({"{}", {{triaxialRun(100), "{}"}}}).sweep.id;
    store.putCorrelations({{kInjection, kInjection, "{}", 0.5, "{}", sweepId}});

    EXPECT_EQ(store.getPacking(kInjection)->packing.data, kInjection);
    EXPECT_EQ(store.listCorrelations(sweepId).at(0).correlation.name, kInjection);
    EXPECT_EQ(store.listCorrelations(sweepId).at(0).correlation.form, kInjection);
    EXPECT_FALSE(store.getPacking("' OR '1'='1"));
}

}  // namespace
}  // namespace graincal::db::testing

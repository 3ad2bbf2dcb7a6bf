// The run cache and deduplication: an identical request (same canonical spec text, engine and
// interpretation versions and kind) is answered by the finished ok run, or joins the identical
// run already in the queue; anything else, including a different spec whose hash collides, is
// a new run.

#include "migrations.hpp"
#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using RunCache = StoreTest;
using RunDeduplication = StoreTest;

TEST_F(RunCache, ReturnsFinishedRunForSameCanonicalSpec) {
    Store store = openStore();
    const std::int64_t runId = completeRun(store, triaxialRun(100));

    const RunSubmission again = store.submitRun(triaxialRun(100));
    EXPECT_EQ(again.origin, RunOrigin::cached);
    EXPECT_EQ(again.run.id, runId);
    EXPECT_EQ(again.run.status, JobStatus::ok);
    EXPECT_EQ(again.run.resultJson, okOutcome().resultJson);

    const auto found = store.findCachedRun(triaxialRun(100));
    ASSERT_TRUE(found);
    EXPECT_EQ(found->id, runId);
    EXPECT_FALSE(store.claimNextRun());
}

TEST_F(RunCache, MissesOnDifferentEngineVersion) {
    Store store = openStore();
    completeRun(store, triaxialRun(100, "1.0.0"));

    EXPECT_FALSE(store.findCachedRun(triaxialRun(100, "1.1.0")));
    EXPECT_EQ(store.submitRun(triaxialRun(100, "1.1.0")).origin, RunOrigin::created);
}

TEST_F(RunCache, MissesOnDifferentInterpretationVersionAndKeepsTheOlderRun) {
    Store store = openStore();
    const std::int64_t older = completeRun(store, triaxialRun(100, "1.0.0", "1"));

    EXPECT_FALSE(store.findCachedRun(triaxialRun(100, "1.0.0", "2")));
    const RunSubmission rerun = store.submitRun(triaxialRun(100, "1.0.0", "2"));
    EXPECT_EQ(rerun.origin, RunOrigin::created);
    EXPECT_EQ(rerun.run.interpretationVersion, "2");
    const auto kept = store.getRun(older);
    ASSERT_TRUE(kept);
    EXPECT_EQ(kept->interpretationVersion, "1");
    EXPECT_EQ(kept->status, JobStatus::ok);
    EXPECT_EQ(store.listRuns({}).total, 2);
}

TEST_F(RunCache, RunsStoredBeforeTheInterpretationVersionAreKeptButNeverServed) {
    std::int64_t oldRun = 0;
    {
        sqlite::Connection connection(databasePath(), sqlite::Connection::Access::readWrite,
                                      std::chrono::milliseconds(1000));
        applyMigrations(connection, schemaMigrations().first(1));
        const std::string spec = triaxialRun(100).specJson;
        const std::string insert =
            "INSERT INTO runs (spec_json, spec_hash, engine_version, kind, status, created_at, "
            "result_json) VALUES ('" +
            spec + "', '" + hashSpec(spec) +
            "', '0.1.0', 'triaxial', 'ok', 0, '{\"peak_friction_angle_deg\":30}')";
        connection.executeScript(insert.c_str());
        oldRun = std::stoll(querySqlite(databasePath(), "SELECT max(id) FROM runs"));
    }
    Store store = openStore();
    const auto kept = store.getRun(oldRun);
    ASSERT_TRUE(kept);
    EXPECT_EQ(kept->engineVersion, "0.1.0");
    EXPECT_EQ(kept->interpretationVersion, "0");
    EXPECT_EQ(kept->resultJson, R"({"peak_friction_angle_deg":30})");
    // Only the interpretation version keeps it from being served: the row itself matches.
    ASSERT_TRUE(store.findCachedRun(triaxialRun(100, "0.1.0", "0")));
    EXPECT_EQ(store.findCachedRun(triaxialRun(100, "0.1.0", "0"))->id, oldRun);
    const RunRequest current = triaxialRun(100, "0.1.0", "1");
    EXPECT_FALSE(store.findCachedRun(current));
    EXPECT_EQ(store.submitRun(current).origin, RunOrigin::created);
}

TEST_F(RunCache, MissesOnDifferentTextEvenWhenTheHashCollides) {
    StoreOptions options;
    options.specHasher = [](std::string_view) { return std::string("0000000000000000"); };
    Store store = openStore(options);
    const std::int64_t runId = completeRun(store, triaxialRun(100));

    EXPECT_FALSE(store.findCachedRun(triaxialRun(200)));
    const RunSubmission other = store.submitRun(triaxialRun(200));
    EXPECT_EQ(other.origin, RunOrigin::created);
    EXPECT_NE(other.run.id, runId);
    EXPECT_EQ(other.run.specHash, "0000000000000000");
    EXPECT_EQ(store.findCachedRun(triaxialRun(100))->id, runId);
}

TEST_F(RunCache, MissesOnDifferentKindOfTest) {
    Store store = openStore();
    completeRun(store, triaxialRun(100));
    RunRequest biaxial = triaxialRun(100);
    biaxial.kind = "biaxial";

    EXPECT_FALSE(store.findCachedRun(biaxial));
}

TEST_F(RunCache, FailedRunIsNotACacheHitAndIsRetriedAsANewRun) {
    Store store = openStore();
    const RunSubmission first = store.submitRun(triaxialRun(100));
    store.claimNextRun();
    RunOutcome failure;
    failure.status = JobStatus::failed;
    failure.failureReason = "servo did not converge";
    store.finishRun(first.run.id, failure);

    EXPECT_FALSE(store.findCachedRun(triaxialRun(100)));
    const RunSubmission retry = store.submitRun(triaxialRun(100));
    EXPECT_EQ(retry.origin, RunOrigin::created);
    EXPECT_NE(retry.run.id, first.run.id);
}

TEST(SpecHash, IsSixteenHexDigitsOfFnv1a) {
    EXPECT_EQ(hashSpec(""), "cbf29ce484222325");
    EXPECT_EQ(hashSpec("a"), "af63dc4c8601ec8c");
    EXPECT_NE(hashSpec(R"({"a":1})"), hashSpec(R"({"a":2})"));
}

TEST_F(RunDeduplication, IdenticalQueuedRequestJoinsTheQueuedRun) {
    Store store = openStore();
    const RunSubmission first = store.submitRun(triaxialRun(100));
    const RunSubmission second = store.submitRun(triaxialRun(100));

    EXPECT_EQ(first.origin, RunOrigin::created);
    EXPECT_EQ(second.origin, RunOrigin::deduplicated);
    EXPECT_EQ(second.run.id, first.run.id);
    EXPECT_EQ(store.listRuns({}).total, 1);
}

TEST_F(RunDeduplication, IdenticalRequestJoinsTheRunningRun) {
    Store store = openStore();
    const RunSubmission first = store.submitRun(triaxialRun(100));
    store.claimNextRun();

    const RunSubmission second = store.submitRun(triaxialRun(100));
    EXPECT_EQ(second.origin, RunOrigin::deduplicated);
    EXPECT_EQ(second.run.id, first.run.id);
    EXPECT_EQ(second.run.status, JobStatus::running);
}

TEST_F(RunDeduplication, QueuedRunOfAnotherInterpretationIsNotJoined) {
    Store store = openStore();
    const RunSubmission first = store.submitRun(triaxialRun(100, "1.0.0", "1"));
    const RunSubmission second = store.submitRun(triaxialRun(100, "1.0.0", "2"));
    EXPECT_EQ(second.origin, RunOrigin::created);
    EXPECT_NE(second.run.id, first.run.id);
}

TEST_F(RunDeduplication, RunBeingCancelledIsNotJoined) {
    Store store = openStore();
    const RunSubmission first = store.submitRun(triaxialRun(100));
    store.claimNextRun();
    ASSERT_EQ(store.cancelRun(first.run.id), CancelOutcome::requested);

    const RunSubmission second = store.submitRun(triaxialRun(100));
    EXPECT_EQ(second.origin, RunOrigin::created);
    EXPECT_NE(second.run.id, first.run.id);
}

}  // namespace
}  // namespace graincal::db::testing

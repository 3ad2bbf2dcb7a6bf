// The run cache and deduplication: an identical request (same canonical spec text, engine
// version and kind) is answered by the finished ok run, or joins the identical run already in
// the queue; anything else, including a different spec whose hash collides, is a new run.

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

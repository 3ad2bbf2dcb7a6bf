// Sweeps: a sweep and its runs are stored in one transaction, each point goes through the run
// cache, and progress is the count of its runs per status.

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using Sweep = StoreTest;

SweepRequest confiningPressureSweep(std::initializer_list<int> pressuresKpa) {
    SweepRequest request{R"({"design":"confining_pressure","levels":3})", {}};
    for (const int pressure : pressuresKpa) {
        request.points.push_back({triaxialRun(pressure), R"({"confining_pressure_kPa":)" +
                                                             std::to_string(pressure) + "}"});
    }
    return request;
}

TEST_F(Sweep, CreatesItsRunsInPointOrderReusingCachedAndQueuedOnes) {
    Store store = openStore();
    const std::int64_t cachedRunId = completeRun(store, triaxialRun(100));
    const std::int64_t queuedRunId = store.submitRun(triaxialRun(200)).run.id;

    const SweepDetail detail = store.createSweep(confiningPressureSweep({100, 200, 400, 400}));

    ASSERT_EQ(detail.runs.size(), 4u);
    EXPECT_EQ(detail.runs[0].runId, cachedRunId);
    EXPECT_EQ(detail.runs[0].status, JobStatus::ok);
    EXPECT_EQ(detail.runs[1].runId, queuedRunId);
    EXPECT_EQ(detail.runs[2].runId, detail.runs[3].runId);
    EXPECT_EQ(detail.runs[2].designParametersJson, R"({"confining_pressure_kPa":400})");
    EXPECT_EQ(detail.sweep.status, JobStatus::queued);
    EXPECT_EQ(detail.sweep.runCounts.ok, 1);
    EXPECT_EQ(detail.sweep.runCounts.queued, 3);
    EXPECT_EQ(store.listRuns({}).total, 3);
}

TEST_F(Sweep, ProgressCountsFollowTheRuns) {
    Store store = openStore();
    const SweepDetail created = store.createSweep(confiningPressureSweep({100, 200, 400}));
    const auto first = store.claimNextRun();
    store.finishRun(first->id, okOutcome());
    store.claimNextRun();

    const auto detail = store.getSweep(created.sweep.id);
    ASSERT_TRUE(detail);
    EXPECT_EQ(detail->sweep.runCounts.ok, 1);
    EXPECT_EQ(detail->sweep.runCounts.running, 1);
    EXPECT_EQ(detail->sweep.runCounts.queued, 1);
    EXPECT_EQ(detail->sweep.runCounts.total(), 3);
    EXPECT_EQ(detail->runs[0].status, JobStatus::ok);
}

TEST_F(Sweep, FailureMidwayLeavesTheDatabaseUnchanged) {
    Store store = openStore();
    SweepRequest request = confiningPressureSweep({100, 200, 400});
    request.points[1].run.specJson = R"({"confining_pressure_kPa": 200)";  // not JSON

    EXPECT_THROW(store.createSweep(request), StoreError);
    EXPECT_EQ(store.listSweeps({}).total, 0);
    EXPECT_EQ(store.listRuns({}).total, 0);
    EXPECT_EQ(querySqlite(databasePath(), "SELECT count(*) FROM sweep_runs"), "0");
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(Sweep, InvalidDesignParametersOfALaterPointLeaveNothing) {
    Store store = openStore();
    SweepRequest request = confiningPressureSweep({100, 200});
    request.points[1].designParametersJson = "confining pressure 200";

    EXPECT_THROW(store.createSweep(request), StoreError);
    EXPECT_EQ(store.listRuns({}).total, 0);
    EXPECT_EQ(store.listSweeps({}).total, 0);
}

TEST_F(Sweep, EmptySweepIsRefused) {
    Store store = openStore();
    EXPECT_THROW(store.createSweep({"{}", {}}), StoreError);
}

TEST_F(Sweep, StatusUpdateSetsFinishTimeForAFinishedSweep) {
    Store store = openStore();
    const auto sweepId = store.createSweep(confiningPressureSweep({100})).sweep.id;

    store.updateSweepStatus(sweepId, JobStatus::running);
    EXPECT_FALSE(store.getSweep(sweepId)->sweep.finishedAtMs);
    store.updateSweepStatus(sweepId, JobStatus::ok);
    EXPECT_EQ(store.getSweep(sweepId)->sweep.status, JobStatus::ok);
    EXPECT_TRUE(store.getSweep(sweepId)->sweep.finishedAtMs);
    EXPECT_THROW(store.updateSweepStatus(sweepId + 1, JobStatus::ok), StoreError);
}

TEST_F(Sweep, ListIsNewestFirstWithCountsAndTotal) {
    Store store = openStore();
    const auto older = store.createSweep(confiningPressureSweep({100, 200})).sweep.id;
    const auto newer = store.createSweep(confiningPressureSweep({400})).sweep.id;

    const auto page = store.listSweeps({1, 0});
    EXPECT_EQ(page.total, 2);
    ASSERT_EQ(page.items.size(), 1u);
    EXPECT_EQ(page.items[0].id, newer);
    EXPECT_EQ(page.items[0].runCounts.total(), 1);
    EXPECT_EQ(store.listSweeps({1, 1}).items.at(0).id, older);
    EXPECT_EQ(store.listSweeps({1, 1}).items.at(0).runCounts.queued, 2);
    EXPECT_FALSE(store.getSweep(newer + 1));
}

}  // namespace
}  // namespace graincal::db::testing

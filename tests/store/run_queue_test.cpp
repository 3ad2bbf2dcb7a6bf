// The job queue: claims are exclusive even under concurrent workers, progress and outcomes
// move a run through its life cycle and nowhere else, cancellation respects what the run is
// doing, and runs interrupted by a crash can be put back in the queue.

#include <bit>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using RunQueue = StoreTest;
using RunCancellation = StoreTest;
using CrashRecovery = StoreTest;

TEST_F(RunQueue, ClaimTakesTheOldestQueuedRunAndMarksItRunning) {
    Store store = openStore();
    const auto first = store.submitRun(triaxialRun(100)).run;
    store.submitRun(triaxialRun(200));

    const auto claimed = store.claimNextRun();
    ASSERT_TRUE(claimed);
    EXPECT_EQ(claimed->id, first.id);
    EXPECT_EQ(claimed->status, JobStatus::running);
    EXPECT_EQ(claimed->attempts, 1);
    EXPECT_TRUE(claimed->startedAtMs);
    EXPECT_EQ(store.getRun(first.id)->status, JobStatus::running);
}

TEST_F(RunQueue, EmptyQueueClaimsNothing) {
    Store store = openStore();
    EXPECT_FALSE(store.claimNextRun());
}

TEST_F(RunQueue, ConcurrentClaimsTakeEveryRunExactlyOnce) {
    Store store = openStore();
    std::set<std::int64_t> queued;
    for (int index = 0; index < 200; ++index)
        queued.insert(store.submitRun(triaxialRun(index)).run.id);

    std::mutex claimedMutex;
    std::vector<std::int64_t> claimed;
    std::vector<std::thread> workers;
    for (int worker = 0; worker < 8; ++worker) {
        workers.emplace_back([&] {
            while (const auto run = store.claimNextRun()) {
                std::lock_guard lock(claimedMutex);
                claimed.push_back(run->id);
            }
        });
    }
    for (auto& worker : workers)
        worker.join();

    EXPECT_EQ(claimed.size(), 200u);
    EXPECT_EQ(std::set<std::int64_t>(claimed.begin(), claimed.end()), queued);
    EXPECT_EQ(store.listRuns({JobStatus::running, std::nullopt, {}}).total, 200);
}

TEST_F(RunQueue, ReadsProceedWhileWorkersWrite) {
    Store store = openStore();
    for (int index = 0; index < 40; ++index)
        store.submitRun(triaxialRun(index));

    std::vector<std::thread> threads;
    for (int worker = 0; worker < 4; ++worker) {
        threads.emplace_back([&] {
            while (const auto run = store.claimNextRun()) {
                store.updateRunProgress(run->id, 50, "shearing");
                store.finishRun(run->id, okOutcome());
            }
        });
    }
    for (int reader = 0; reader < 4; ++reader) {
        threads.emplace_back([&] {
            for (int read = 0; read < 50; ++read) {
                const auto page = store.listRuns({});
                EXPECT_EQ(page.total, 40);
                for (const auto& run : page.items)
                    EXPECT_TRUE(store.getRun(run.id));
            }
        });
    }
    for (auto& thread : threads)
        thread.join();

    EXPECT_EQ(store.listRuns({JobStatus::ok, std::nullopt, {}}).total, 40);
}

TEST_F(RunQueue, ProgressIsRecordedForARunningRun) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();

    EXPECT_FALSE(store.updateRunProgress(run.id, 42.5, "shearing"));
    const auto stored = store.getRun(run.id);
    EXPECT_DOUBLE_EQ(stored->progress, 42.5);
    EXPECT_EQ(stored->phase, "shearing");
}

TEST_F(RunQueue, ProgressOfAQueuedRunOrOutOfRangeIsRefused) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;

    EXPECT_THROW(store.updateRunProgress(run.id, 10, "compressing"), StoreError);
    store.claimNextRun();
    EXPECT_THROW(store.updateRunProgress(run.id, 101, "compressing"), StoreError);
    EXPECT_THROW(store.updateRunProgress(run.id, std::nan(""), "compressing"), StoreError);
}

TEST_F(RunQueue, FinishedOkRunKeepsItsResultAndCurvesExactly) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();
    RunOutcome outcome = okOutcome();
    outcome.curves = {
        {"deviator",
         {"axial_strain", "deviator_stress_kPa"},
         {0.0, 0.0, 0.01, 123.456789, 0.02, 1e-300}},
        {"volumetric",
         {"axial_strain", "volumetric_strain"},
         {0.1, -0.0, std::numeric_limits<double>::infinity(), std::nan("")}},
        {"empty", {"time_s"}, {}},
    };
    store.finishRun(run.id, outcome);

    const auto stored = store.getRun(run.id);
    EXPECT_EQ(stored->status, JobStatus::ok);
    EXPECT_EQ(stored->resultJson, outcome.resultJson);
    EXPECT_EQ(stored->wallSeconds, 12.5);
    EXPECT_DOUBLE_EQ(stored->progress, 100);
    EXPECT_TRUE(stored->finishedAtMs);

    const auto curves = store.getRunCurves(run.id);
    ASSERT_EQ(curves.size(), 3u);
    for (std::size_t index = 0; index < curves.size(); ++index) {
        EXPECT_EQ(curves[index].name, outcome.curves[index].name);
        EXPECT_EQ(curves[index].columns, outcome.curves[index].columns);
        ASSERT_EQ(curves[index].values.size(), outcome.curves[index].values.size());
        for (std::size_t value = 0; value < curves[index].values.size(); ++value) {
            EXPECT_EQ(std::bit_cast<std::uint64_t>(curves[index].values[value]),
                      std::bit_cast<std::uint64_t>(outcome.curves[index].values[value]));
        }
    }
}

TEST_F(RunQueue, FailedRunKeepsReasonAndPartialResult) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();
    RunOutcome failure;
    failure.status = JobStatus::failed;
    failure.failureReason = "unbalanced force stayed above 0.01";
    failure.resultJson = R"({"reached_axial_strain":0.07})";
    store.finishRun(run.id, failure);

    const auto stored = store.getRun(run.id);
    EXPECT_EQ(stored->status, JobStatus::failed);
    EXPECT_EQ(stored->failureReason, failure.failureReason);
    EXPECT_EQ(stored->resultJson, failure.resultJson);
}

TEST_F(RunQueue, FinishingARunThatIsNotRunningChangesNothing) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;

    EXPECT_THROW(store.finishRun(run.id, okOutcome()), StoreError);
    EXPECT_EQ(store.getRun(run.id)->status, JobStatus::queued);
    store.claimNextRun();
    store.finishRun(run.id, okOutcome());
    EXPECT_THROW(store.finishRun(run.id, okOutcome()), StoreError);
}

TEST_F(RunQueue, CurvesThatFailMidwayLeaveTheRunRunning) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();
    RunOutcome outcome = okOutcome();
    outcome.curves = {{"deviator", {"axial_strain"}, {0.0}}, {"deviator", {"axial_strain"}, {1.0}}};

    EXPECT_THROW(store.finishRun(run.id, outcome), StoreError);
    EXPECT_EQ(store.getRun(run.id)->status, JobStatus::running);
    EXPECT_TRUE(store.getRunCurves(run.id).empty());
}

TEST_F(RunQueue, IncompleteOutcomesAreRefused) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();

    RunOutcome noResult;
    EXPECT_THROW(store.finishRun(run.id, noResult), StoreError);
    RunOutcome noReason;
    noReason.status = JobStatus::failed;
    EXPECT_THROW(store.finishRun(run.id, noReason), StoreError);
    RunOutcome notFinished = okOutcome();
    notFinished.status = JobStatus::running;
    EXPECT_THROW(store.finishRun(run.id, notFinished), StoreError);
    RunOutcome raggedCurve = okOutcome();
    raggedCurve.curves = {{"deviator", {"axial_strain", "deviator_stress_kPa"}, {0.0}}};
    EXPECT_THROW(store.finishRun(run.id, raggedCurve), StoreError);
}

TEST_F(RunCancellation, QueuedRunIsCancelledAtOnceAndNeverClaimed) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;

    EXPECT_EQ(store.cancelRun(run.id), CancelOutcome::cancelled);
    const auto stored = store.getRun(run.id);
    EXPECT_EQ(stored->status, JobStatus::cancelled);
    EXPECT_TRUE(stored->finishedAtMs);
    EXPECT_FALSE(store.claimNextRun());
}

TEST_F(RunCancellation, RunningRunIsFlaggedForItsWorker) {
    Store store = openStore();
    const auto run = store.submitRun(triaxialRun(100)).run;
    store.claimNextRun();

    EXPECT_EQ(store.cancelRun(run.id), CancelOutcome::requested);
    EXPECT_EQ(store.getRun(run.id)->status, JobStatus::running);
    EXPECT_TRUE(store.getRun(run.id)->cancelRequested);
    EXPECT_TRUE(store.updateRunProgress(run.id, 60, "shearing"));

    RunOutcome cancelled;
    cancelled.status = JobStatus::cancelled;
    store.finishRun(run.id, cancelled);
    EXPECT_EQ(store.getRun(run.id)->status, JobStatus::cancelled);
}

TEST_F(RunCancellation, FinishedOrUnknownRunIsLeftAlone) {
    Store store = openStore();
    const std::int64_t runId = completeRun(store, triaxialRun(100));

    EXPECT_EQ(store.cancelRun(runId), CancelOutcome::alreadyFinished);
    EXPECT_EQ(store.getRun(runId)->status, JobStatus::ok);
    EXPECT_EQ(store.cancelRun(runId + 1000), CancelOutcome::notFound);
}

TEST_F(CrashRecovery, RunLeftRunningIsRequeuedOnReopen) {
    std::int64_t runId = 0;
    {
        Store store = openStore();
        runId = store.submitRun(triaxialRun(100)).run.id;
        store.claimNextRun();
        store.updateRunProgress(runId, 30, "compressing");
    }
    Store reopened = openStore();
    EXPECT_EQ(reopened.requeueInterruptedRuns(), 1);

    const auto run = reopened.getRun(runId);
    EXPECT_EQ(run->status, JobStatus::queued);
    EXPECT_FALSE(run->startedAtMs);
    EXPECT_DOUBLE_EQ(run->progress, 0);
    EXPECT_EQ(run->phase, "");
    const auto reclaimed = reopened.claimNextRun();
    ASSERT_TRUE(reclaimed);
    EXPECT_EQ(reclaimed->id, runId);
    EXPECT_EQ(reclaimed->attempts, 2);
}

TEST_F(CrashRecovery, RunWhoseCancellationWasRequestedBecomesCancelled) {
    Store store = openStore();
    const auto kept = store.submitRun(triaxialRun(100)).run;
    const auto doomed = store.submitRun(triaxialRun(200)).run;
    store.claimNextRun();
    store.claimNextRun();
    store.cancelRun(doomed.id);

    EXPECT_EQ(store.requeueInterruptedRuns(), 1);
    EXPECT_EQ(store.getRun(kept.id)->status, JobStatus::queued);
    EXPECT_EQ(store.getRun(doomed.id)->status, JobStatus::cancelled);
}

}  // namespace
}  // namespace graincal::db::testing

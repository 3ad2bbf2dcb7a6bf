// Soil reports: a report and its runs are stored in one transaction, each run goes through the
// run cache (and says whether the cache answered it), progress is the count of its runs per
// status, and a report finishes once, ok only with its report.

#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using SoilReport = StoreTest;

std::vector<SoilReportRunRequest> shearRuns(std::initializer_list<int> pressuresKpa) {
    std::vector<SoilReportRunRequest> runs;
    for (const int pressure : pressuresKpa)
        runs.push_back({triaxialRun(pressure), R"({"test":"shear","seed":1,"confining_kPa":)" +
                                                   std::to_string(pressure) + "}"});
    return runs;
}

TEST_F(SoilReport, CreatesItsRunsInOrderSayingWhichTheCacheAnswered) {
    Store store = openStore();
    const std::int64_t cachedRunId = completeRun(store, triaxialRun(100));
    const std::int64_t queuedRunId = store.submitRun(triaxialRun(200)).run.id;

    const SoilReportDetail detail =
        store.createSoilReport(R"({"replicates":1})", shearRuns({100, 200, 400}));

    ASSERT_EQ(detail.runs.size(), 3u);
    EXPECT_EQ(detail.runs[0].runId, cachedRunId);
    EXPECT_TRUE(detail.runs[0].fromCache);
    EXPECT_EQ(detail.runs[1].runId, queuedRunId);
    EXPECT_FALSE(detail.runs[1].fromCache);  // joined, not answered
    EXPECT_FALSE(detail.runs[2].fromCache);
    EXPECT_EQ(detail.runs[2].roleJson, R"({"test":"shear","seed":1,"confining_kPa":400})");
    EXPECT_EQ(detail.report.status, JobStatus::queued);
    EXPECT_EQ(detail.report.runCounts.ok, 1);
    EXPECT_EQ(detail.report.runCounts.queued, 2);
    EXPECT_FALSE(detail.report.reportJson);
    EXPECT_EQ(store.listRuns({}).total, 3);
}

TEST_F(SoilReport, FinishesOnceAndOkOnlyWithItsReport) {
    Store store = openStore();
    const std::int64_t id = store.createSoilReport("{}", shearRuns({100})).report.id;
    store.markSoilReportRunning(id);
    EXPECT_EQ(store.getSoilReport(id)->report.status, JobStatus::running);
    EXPECT_THROW(store.finishSoilReport(id, {JobStatus::ok, std::nullopt, std::nullopt}),
                 StoreError);
    EXPECT_THROW(store.finishSoilReport(id, {JobStatus::failed, std::nullopt, std::nullopt}),
                 StoreError);
    EXPECT_THROW(store.finishSoilReport(id, {JobStatus::running, R"({})", std::nullopt}),
                 StoreError);

    store.finishSoilReport(id, {JobStatus::ok, R"({"parameters":{}})", std::nullopt});
    const auto finished = store.getSoilReport(id);
    ASSERT_TRUE(finished);
    EXPECT_EQ(finished->report.status, JobStatus::ok);
    EXPECT_EQ(finished->report.reportJson, R"({"parameters":{}})");
    EXPECT_TRUE(finished->report.finishedAtMs);
    EXPECT_THROW(store.finishSoilReport(id, {JobStatus::cancelled, std::nullopt, "late"}),
                 StoreError);
    EXPECT_THROW(store.markSoilReportRunning(id), StoreError);
}

TEST_F(SoilReport, AFailureMidwayLeavesNothingAndEmptyIsRefused) {
    Store store = openStore();
    auto runs = shearRuns({100, 200});
    runs[1].roleJson = "shear at 200";  // not JSON
    EXPECT_THROW(store.createSoilReport("{}", runs), StoreError);
    EXPECT_THROW(store.createSoilReport("{}", {}), StoreError);
    EXPECT_EQ(store.listSoilReports({}).total, 0);
    EXPECT_EQ(store.listRuns({}).total, 0);
    EXPECT_EQ(querySqlite(databasePath(), "SELECT count(*) FROM soil_report_runs"), "0");
}

TEST_F(SoilReport, ListsNewestFirstWithProgress) {
    Store store = openStore();
    const std::int64_t first = store.createSoilReport("{}", shearRuns({100})).report.id;
    const std::int64_t second = store.createSoilReport("{}", shearRuns({100, 200})).report.id;
    const Page<SoilReportRecord> page = store.listSoilReports({.limit = 10, .offset = 0});
    EXPECT_EQ(page.total, 2);
    ASSERT_EQ(page.items.size(), 2u);
    EXPECT_EQ(page.items[0].id, second);
    EXPECT_EQ(page.items[0].runCounts.total(), 2);  // its run at 100 kPa is the first one's
    EXPECT_EQ(store.listRuns({}).total, 2);
    EXPECT_EQ(page.items[1].id, first);
    EXPECT_FALSE(store.getSoilReport(999));
}

}  // namespace
}  // namespace graincal::db::testing

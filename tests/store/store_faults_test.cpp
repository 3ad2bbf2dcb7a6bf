// The faults a store meets in the field, each provoked for real: a full disk and a failed write
// through the FaultyDisk VFS, the write lock held by a second process, and files damaged on disk.
// Each checks what the store answers, that the reason is given with SQLite's code, that no
// finished run is lost, and that the file is intact once the fault is gone.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "faulty_disk.hpp"
#include "lock_holder.hpp"
#include "store_test_support.hpp"

namespace graincal::db::testing {
namespace {

using std::chrono::milliseconds;

RunOutcome outcomeWithCurve() {
    RunOutcome outcome = okOutcome(R"({"status":"ok","peak_friction_angle_deg":31.25})");
    outcome.curves.push_back({"shear", {"axial_strain", "q_kPa"}, {0.0, 0.0, 0.01, 55.5}});
    return outcome;
}

std::int64_t claimOne(Store& store, int pressure) {
    store.submitRun(triaxialRun(pressure));
    const auto claimed = store.claimNextRun();
    if (!claimed) throw std::runtime_error("nothing to claim");
    return claimed->id;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class StoreFaults : public StoreTest {
  protected:
    std::filesystem::path spillFile() const { return databasePath().string() + ".unrecorded"; }

    // A run claimed and finished with `outcome` on a full disk, by a process that then stops
    // before the disk has room again: the outcome is left in the spill file only.
    std::int64_t runFinishedOnAFullDisk(const RunOutcome& outcome) {
        FaultyDisk disk;
        Store store = openStore();
        const std::int64_t runId = claimOne(store, 100);
        disk.fill();
        EXPECT_FALSE(store.finishRun(runId, outcome).recorded);
        return runId;
    }

    // Opening the damaged store (`what`) is refused as corrupt, and leaves its file as it was.
    void expectRefusedAsCorruptUntouched(const std::string& what) {
        const std::string before = readFile(databasePath());
        try {
            openStore();
            ADD_FAILURE() << what << " was opened";
        } catch (const StoreError& error) {
            EXPECT_EQ(conditionOf(error.sqliteCode()), StoreCondition::corrupt) << error.what();
        }
        EXPECT_EQ(readFile(databasePath()), before);
    }
};

TEST_F(StoreFaults, FullDiskKeepsTheFinishedOutcomeAndCommitsItWhenThereIsRoom) {
    FaultyDisk disk;
    Store store = openStore();
    const std::int64_t runId = claimOne(store, 100);

    disk.fill();
    const RunRecording recording = store.finishRun(runId, outcomeWithCurve());
    EXPECT_GT(disk.refusedWrites(), 0);
    EXPECT_FALSE(recording.recorded);
    EXPECT_TRUE(recording.spilled);
    EXPECT_EQ(recording.condition, StoreCondition::full);
    EXPECT_EQ(recording.sqliteCode, SQLITE_FULL);

    // In between, the run reads as finished, marked as not yet recorded; health says why.
    const RunRecord waiting = *store.getRun(runId);
    EXPECT_EQ(waiting.status, JobStatus::ok);
    EXPECT_FALSE(waiting.outcomeRecorded);
    EXPECT_EQ(waiting.resultJson, outcomeWithCurve().resultJson);
    EXPECT_EQ(store.getRunCurves(runId).at(0).values, outcomeWithCurve().curves[0].values);
    const StoreHealth full = store.health();
    EXPECT_EQ(full.condition, StoreCondition::full);
    EXPECT_EQ(full.sqliteCode, SQLITE_FULL);
    EXPECT_EQ(full.unrecordedRuns, 1);
    EXPECT_TRUE(std::filesystem::exists(spillFile()));
    // Listings filter it by the status it shows: among the finished ones, not the running.
    const auto listed = [&](JobStatus status) {
        RunFilter filter;
        filter.status = status;
        return store.listRuns(filter);
    };
    ASSERT_EQ(listed(JobStatus::ok).total, 1);
    EXPECT_EQ(listed(JobStatus::ok).items.at(0).id, runId);
    EXPECT_FALSE(listed(JobStatus::ok).items.at(0).outcomeRecorded);
    EXPECT_EQ(listed(JobStatus::running).total, 0);
    EXPECT_TRUE(listed(JobStatus::running).items.empty());
    try {
        store.submitRun(triaxialRun(200));
        ADD_FAILURE() << "a write on a full disk went through";
    } catch (const StoreError& error) {
        EXPECT_EQ(error.sqliteCode(), SQLITE_FULL);
    }
    EXPECT_EQ(store.recordKeptOutcomes(), 1);
    // A write that changes nothing (no run to claim) lands on a full disk too: it is no sign the
    // disk has room again.
    EXPECT_FALSE(store.claimNextRun());
    EXPECT_EQ(store.health().condition, StoreCondition::full);

    disk.heal();
    EXPECT_EQ(store.recordKeptOutcomes(), 0);
    const RunRecord recorded = *store.getRun(runId);
    EXPECT_EQ(recorded.status, JobStatus::ok);
    EXPECT_TRUE(recorded.outcomeRecorded);
    EXPECT_EQ(recorded.resultJson, outcomeWithCurve().resultJson);
    EXPECT_EQ(recorded.finishedAtMs, waiting.finishedAtMs);
    EXPECT_EQ(store.getRunCurves(runId).at(0).values, outcomeWithCurve().curves[0].values);
    EXPECT_EQ(listed(JobStatus::ok).total, 1);
    EXPECT_EQ(listed(JobStatus::running).total, 0);
    EXPECT_EQ(store.health().condition, StoreCondition::ok);
    EXPECT_FALSE(std::filesystem::exists(spillFile()));
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(StoreFaults, TheNextWriteCommitsWhatWasKeptFirst) {
    FaultyDisk disk;
    Store store = openStore();
    const std::int64_t runId = claimOne(store, 100);
    disk.failWrite(1, SQLITE_IOERR_WRITE);
    const RunRecording recording = store.finishRun(runId, okOutcome());
    EXPECT_EQ(disk.refusedWrites(), 1);
    EXPECT_FALSE(recording.recorded);
    EXPECT_EQ(recording.sqliteCode, SQLITE_IOERR_WRITE);
    EXPECT_EQ(store.health().condition, StoreCondition::ioError);

    store.submitRun(triaxialRun(200));  // an ordinary write, not asked to record anything
    EXPECT_EQ(store.health().unrecordedRuns, 0);
    EXPECT_EQ(store.health().condition, StoreCondition::ok);
    EXPECT_EQ(
        querySqlite(databasePath(), "SELECT status FROM runs WHERE id = " + std::to_string(runId)),
        "ok");
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(StoreFaults, AKeptOutcomeOutlivesTheProcessThroughTheSpillFile) {
    const std::int64_t runId = runFinishedOnAFullDisk(outcomeWithCurve());
    Store reopened = openStore();
    EXPECT_EQ(reopened.requeueInterruptedRuns(), 0);  // committed, not run again
    const RunRecord run = *reopened.getRun(runId);
    EXPECT_EQ(run.status, JobStatus::ok);
    EXPECT_EQ(run.resultJson, outcomeWithCurve().resultJson);
    EXPECT_EQ(reopened.getRunCurves(runId).at(0).values, outcomeWithCurve().curves[0].values);
    EXPECT_FALSE(std::filesystem::exists(spillFile()));
    EXPECT_TRUE(reopened.integrityCheck());
}

TEST_F(StoreFaults, WithoutItsSpillFileTheRunIsRequeuedAndItsRecordSaysWhy) {
    const std::int64_t runId = runFinishedOnAFullDisk(okOutcome());
    std::filesystem::remove(spillFile());  // e.g. the disk had no room for it either
    Store reopened = openStore();
    EXPECT_EQ(reopened.requeueInterruptedRuns(), 1);
    const RunRecord run = *reopened.getRun(runId);
    EXPECT_EQ(run.status, JobStatus::queued);
    ASSERT_TRUE(run.requeueReason);
    EXPECT_NE(run.requeueReason->find("attempt 1 stopped before the run ended"), std::string::npos)
        << *run.requeueReason;
    EXPECT_TRUE(reopened.integrityCheck());
}

TEST_F(StoreFaults, ATornSpillLineIsSkippedAndTheRestRecorded) {
    std::int64_t first = 0, second = 0;
    {
        FaultyDisk disk;
        Store store = openStore();
        first = claimOne(store, 100);
        second = claimOne(store, 200);
        disk.fill();
        EXPECT_FALSE(store.finishRun(first, okOutcome()).recorded);
        EXPECT_FALSE(store.finishRun(second, okOutcome()).recorded);
    }
    const std::string spilled = readFile(spillFile());
    std::ofstream(spillFile(), std::ios::binary | std::ios::trunc)
        << spilled.substr(0, spilled.size() - 20);  // the second line cut short
    Store reopened = openStore();
    EXPECT_EQ(reopened.requeueInterruptedRuns(), 1);
    EXPECT_EQ(reopened.getRun(first)->status, JobStatus::ok);
    EXPECT_EQ(reopened.getRun(second)->status, JobStatus::queued);
}

TEST_F(StoreFaults, ALockHeldBySecondProcessDelaysAWriteWithinTheRetries) {
    Store store =
        openStore({.busyTimeout = milliseconds(100), .busyRetryBudget = milliseconds(20000)});
    const std::int64_t runId = claimOne(store, 100);
    LockHolder holder(databasePath(), 1.5);
    const auto started = std::chrono::steady_clock::now();
    const RunRecording recording = store.finishRun(runId, okOutcome());
    const auto waited = std::chrono::steady_clock::now() - started;
    EXPECT_TRUE(recording.recorded);
    EXPECT_GT(waited, milliseconds(1000));  // it did meet the lock, and waited it out
    EXPECT_EQ(holder.finish(), 0);
    EXPECT_EQ(store.getRun(runId)->status, JobStatus::ok);
    EXPECT_EQ(store.health().condition, StoreCondition::ok);
    EXPECT_TRUE(store.integrityCheck());
}

TEST_F(StoreFaults, ALockHeldPastTheRetriesSaysBusyAndLosesNothing) {
    Store store =
        openStore({.busyTimeout = milliseconds(50), .busyRetryBudget = milliseconds(300)});
    const std::int64_t runId = claimOne(store, 100);
    {
        LockHolder holder(databasePath(), 2.0);
        const RunRecording recording = store.finishRun(runId, okOutcome());
        EXPECT_FALSE(recording.recorded);
        EXPECT_EQ(recording.condition, StoreCondition::busy);
        EXPECT_EQ(store.health().condition, StoreCondition::busy);
        EXPECT_EQ(store.health().sqliteCode & 0xff, SQLITE_BUSY);
        EXPECT_EQ(store.getRun(runId)->status, JobStatus::ok);  // reads go on beside the lock
        EXPECT_EQ(holder.finish(), 0);
    }
    EXPECT_EQ(store.recordKeptOutcomes(), 0);
    EXPECT_TRUE(store.getRun(runId)->outcomeRecorded);
    EXPECT_EQ(store.health().condition, StoreCondition::ok);
    EXPECT_TRUE(store.integrityCheck());
}

// A store with some runs in it, closed so that everything is in the main file.
void fillAndClose(Store store) {
    for (int pressure = 50; pressure <= 400; pressure += 50)
        completeRun(store, triaxialRun(pressure));
}

TEST_F(StoreFaults, ATruncatedFileIsRefusedUntouched) {
    fillAndClose(openStore());
    const auto size = std::filesystem::file_size(databasePath());
    std::filesystem::resize_file(databasePath(), size / 2);
    expectRefusedAsCorruptUntouched("a truncated store");
    const StoreCheck check = checkStoreFile(databasePath());
    EXPECT_FALSE(check.intact);
    EXPECT_FALSE(check.problems.empty());
}

TEST_F(StoreFaults, APageOfGarbageIsRefusedUntouched) {
    fillAndClose(openStore());
    const int pageSize = std::stoi(querySqlite(databasePath(), "PRAGMA page_size"));
    {
        std::fstream file(databasePath(), std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(pageSize);  // page 2: the first table's root
        for (int index = 0; index < pageSize; ++index)
            file.put(static_cast<char>((index * 37 + 11) & 0xff));
    }
    expectRefusedAsCorruptUntouched("a store with a page of garbage");
    EXPECT_FALSE(checkStoreFile(databasePath()).intact);
}

TEST_F(StoreFaults, ANewerSchemaIsRefusedAsSuch) {
    fillAndClose(openStore());
    querySqlite(databasePath(), "PRAGMA user_version = 99");
    EXPECT_THROW(openStore(), NewerSchemaError);
    const StoreCheck check = checkStoreFile(databasePath());
    EXPECT_EQ(check.schemaVersion, 99);
    EXPECT_LT(check.newestKnownVersion, 99);
}

TEST_F(StoreFaults, BackupCopiesALiveStoreAndNeverOverwrites) {
    Store store = openStore();
    completeRun(store, triaxialRun(100));
    const std::filesystem::path copy = databasePath().parent_path() / "copy.sqlite";
    EXPECT_GT(backupStore(databasePath(), copy), 0);
    EXPECT_EQ(querySqlite(copy, "SELECT COUNT(*) FROM runs WHERE status = 'ok'"), "1");
    EXPECT_TRUE(checkStoreFile(copy).intact);
    EXPECT_EQ(checkStoreFile(copy).schemaVersion, store.diagnostics().schemaVersion);
    EXPECT_THROW(backupStore(databasePath(), copy), StoreError);
}

}  // namespace
}  // namespace graincal::db::testing

#pragma once
// Finished runs whose outcome the database refused (a full disk, a read-only file, an I/O error,
// a lock held past the retries). A run takes minutes and its outcome exists nowhere else, so it
// is kept: in memory, and appended to a spill file beside the database (`<db>.unrecorded`, one
// JSON object per line, fsynced) so that it survives the process. Every later write commits
// the kept outcomes first; opening the store reads the spill file back, so a process that
// stopped before the disk had room loses nothing either.
//
// The spill file is only ever appended to while outcomes wait and removed once none does; a
// line for a run that is already finished in the database is stale and skipped, and a torn
// last line (the disk filled mid-write) is skipped too.

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "graincal/store/store.hpp"
#include "sqlite.hpp"

namespace graincal::db {

struct KeptOutcome {
    RunOutcome outcome;
    std::int64_t finishedAtMs = 0;
};

class KeptOutcomes {
  public:
    explicit KeptOutcomes(std::filesystem::path spillFile);

    // Reads the spill file left by an earlier process, if any.
    void load();
    // Returns whether the outcome also reached the spill file.
    bool keep(std::int64_t runId, const KeptOutcome& kept);
    // Commits what is kept, oldest run first, each in its own transaction; stops at the first
    // refusal that means the store still cannot write (it is noted on the pool by the caller).
    // Returns the refusal, if any.
    std::optional<StoreError> commit(sqlite::Connection& writer);

    // What is kept now. A reader takes it *before* reading the database: the commit erases an
    // outcome only after its transaction landed, so a row read after the copy either is
    // finished already or has its outcome in the copy. (Read the other way round, a commit
    // between the two reads showed a finished run as `running` with its outcome recorded.)
    std::map<std::int64_t, KeptOutcome> snapshot() const;
    // A record of a run whose outcome is in the snapshot shows that outcome.
    static void overlay(RunRecord& run, const std::map<std::int64_t, KeptOutcome>& snapshot);
    std::optional<std::vector<Curve>> curves(std::int64_t runId) const;
    std::int64_t size() const;
    const std::filesystem::path& spillFile() const { return spillFile_; }

  private:
    bool append(std::int64_t runId, const KeptOutcome& kept);

    std::filesystem::path spillFile_;
    mutable std::mutex mutex_;
    std::map<std::int64_t, KeptOutcome> kept_;
};

// The UPDATE that finishes a run, shared by finishRun and the commit of kept outcomes; a kept
// one may find its run back in the queue (an earlier start re-queued it) and still finishes it.
void finishRunIn(sqlite::Connection& connection, std::int64_t runId, const RunOutcome& outcome,
                 std::int64_t finishedAtMs, bool alsoFromQueued);

}  // namespace graincal::db

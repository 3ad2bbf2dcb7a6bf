#pragma once
// The job queue's workers: a fixed number of threads, each claiming the oldest queued run from
// the store and running it (run_execution.hpp). Two backends: threads that run the laboratory
// themselves, and threads that each stand for a slot of another MPI rank and run through it
// (rank_coordinator.hpp); a run is claimed, stored and cancelled the same way on either. The queue
// itself is the runs table, so a restart loses nothing and every claim is atomic in SQLite; the
// pool only decides when to look. Idle workers sleep on a condition variable woken by each
// submission, and also look every few seconds in case a run was queued from outside this process.
//
// Draining: drain() stops new claims, waits up to the grace period for running runs, then
// raises `interrupted` on the rest and joins the threads. Interrupted runs stay `running` in the
// store; the server re-queues them once no worker is left (Store::requeueInterruptedRuns).
//
// Every look is a write, and every write first commits the outcomes the store kept while it could
// not write (Store::finishRun): the idle look, and the backoff after a failed claim, are the timer
// that records them once the disk has room or the lock is free.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "graincal/jobs/run_backend.hpp"
#include "graincal/jobs/run_execution.hpp"
#include "graincal/store/store.hpp"

namespace graincal::service {

class WorkerPool {
  public:
    WorkerPool(db::Store& store, const RunBackend& laboratory,
               std::chrono::milliseconds progressInterval);
    ~WorkerPool();
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    /// Threads that run on this process's laboratory.
    void start(int workers);
    /// More threads, each running its runs through `runner` instead (another rank's slots):
    /// claimed, progressed, cancelled and stored exactly as the others' runs.
    void addWorkers(int workers, LabRunner runner);
    /// A run was queued: wake one sleeping worker.
    void wake();
    /// Tells the worker running this run, if it is one of ours, to stop it.
    void cancel(std::int64_t runId);
    void drain(std::chrono::milliseconds grace);

    int size() const { return static_cast<int>(threads_.size()); }

  private:
    void work(const RunBackend& laboratory);
    bool waitForWork(std::uint64_t submissionsSeen, std::chrono::milliseconds timeout);

    db::Store& store_;
    const RunBackend& laboratory_;
    std::chrono::milliseconds progressInterval_;

    std::mutex mutex_;
    std::condition_variable wakeup_;    // submissions and stopping
    std::condition_variable finished_;  // a run left active_
    bool stopping_ = false;
    bool interrupting_ = false;
    std::uint64_t submissions_ = 0;
    std::map<std::int64_t, std::shared_ptr<RunSignals>> active_;
    std::vector<std::unique_ptr<RunBackend>> runners_;  // the added workers' laboratories
    std::vector<std::thread> threads_;
};

}  // namespace graincal::service

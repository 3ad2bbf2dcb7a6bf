#include "graincal/jobs/worker_pool.hpp"

#include <string>

#include "graincal/jobs/log.hpp"

namespace graincal::service {
namespace {

// How often an idle worker looks at the store without being woken, and how long it backs off
// after the store failed.
constexpr std::chrono::milliseconds kIdleLook{2000};
constexpr std::chrono::milliseconds kStoreBackoff{1000};

}  // namespace

WorkerPool::WorkerPool(db::Store& store, const RunBackend& laboratory,
                       std::chrono::milliseconds progressInterval)
    : store_(store), laboratory_(laboratory), progressInterval_(progressInterval) {}

void WorkerPool::start(int workers) {
    for (int index = 0; index < workers; ++index)
        threads_.emplace_back([this] { work(laboratory_); });
}

void WorkerPool::addWorkers(int workers, LabRunner runner) {
    auto laboratory = std::make_unique<RunBackend>(laboratory_);
    laboratory->run = std::move(runner);
    const RunBackend* shared = laboratory.get();
    runners_.push_back(std::move(laboratory));
    for (int index = 0; index < workers; ++index)
        threads_.emplace_back([this, shared] { work(*shared); });
}

WorkerPool::~WorkerPool() {
    drain(std::chrono::milliseconds(0));
}

void WorkerPool::wake() {
    {
        std::lock_guard lock(mutex_);
        ++submissions_;
    }
    wakeup_.notify_one();
}

void WorkerPool::cancel(std::int64_t runId) {
    std::lock_guard lock(mutex_);
    if (auto found = active_.find(runId); found != active_.end()) {
        found->second->cancelRequested = true;
    }
}

void WorkerPool::drain(std::chrono::milliseconds grace) {
    {
        std::unique_lock lock(mutex_);
        stopping_ = true;
        wakeup_.notify_all();
        finished_.wait_for(lock, grace, [this] { return active_.empty(); });
        // Raised even when all finished in time: a worker that claimed a run just as the drain
        // began is told at once instead of running it to the end.
        interrupting_ = true;
        for (auto& [runId, signals] : active_)
            signals->interrupted = true;
    }
    for (std::thread& thread : threads_) {
        if (thread.joinable()) thread.join();
    }
}

bool WorkerPool::waitForWork(std::uint64_t submissionsSeen, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    wakeup_.wait_for(lock, timeout, [&] { return stopping_ || submissions_ != submissionsSeen; });
    return !stopping_;
}

void WorkerPool::work(const RunBackend& laboratory) {
    // A store that cannot write refuses every claim; saying so once per change is enough.
    std::string lastClaimFailure;
    while (true) {
        std::uint64_t submissionsSeen = 0;
        {
            std::lock_guard lock(mutex_);
            if (stopping_) return;
            submissionsSeen = submissions_;
        }
        std::optional<db::RunRecord> run;
        try {
            run = store_.claimNextRun();
        } catch (const std::exception& error) {
            if (error.what() != lastClaimFailure) {
                lastClaimFailure = error.what();
                logLine("claiming a run failed (retried every second): " + lastClaimFailure);
            }
            if (!waitForWork(submissionsSeen, kStoreBackoff)) return;
            continue;
        }
        lastClaimFailure.clear();
        if (!run) {
            if (!waitForWork(submissionsSeen, kIdleLook)) return;
            continue;
        }
        // There may be more where this came from (a sweep queues all its runs at once and wakes
        // one worker): the next idle worker looks too, and so on until one finds none.
        wake();
        auto signals = std::make_shared<RunSignals>();
        {
            std::lock_guard lock(mutex_);
            signals->interrupted = interrupting_;
            active_[run->id] = signals;
        }
        executeRun(store_, laboratory, *run, *signals, progressInterval_);
        {
            std::lock_guard lock(mutex_);
            active_.erase(run->id);
        }
        finished_.notify_all();
    }
}

}  // namespace graincal::service

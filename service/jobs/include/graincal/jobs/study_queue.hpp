#pragma once
// Sweeps, calibrations and soil reports are studies: each follows many runs for minutes or hours on
// a thread of its own that mostly waits, while the DEM runs it causes go through the workers' queue
// like any other run. The study queue bounds those threads: at most `threads` studies at once, the
// others wait in the order they came, so a burst of POSTs does not become a burst of threads.
//
// Signals. A study polls its own: `cancelRequested` (DELETE on that study) and `stopping` (the
// server stops). They are separate because a sweep stopped by a shutdown must leave its runs
// alone for the next start, while a calibration ends either way. A waiting study that is
// cancelled is taken out of the queue and never starts; the caller records that.
//
// stop() drops the waiting studies (their rows stay queued in the store, for the next start),
// raises `stopping` on the running ones and joins the threads, so no study touches the store
// or the workers after it returns. Whatever a study throws is logged: it never takes the server
// down, and the thread goes on with the next study.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace graincal::service {

struct StudySignals {
    std::atomic<bool> cancelRequested{false};
    std::atomic<bool> stopping{false};
    bool cancelledOrStopping() const { return cancelRequested || stopping; }
};

enum class StudyKind { sweep, calibration, soilReport };

class StudyQueue {
  public:
    using Study = std::function<void(const StudySignals& signals)>;
    enum class Cancellation { removed, requested, unknown };

    /// `waitingLimit`: how many studies may wait before acceptsMore() says no.
    StudyQueue(int threads, std::size_t waitingLimit);
    ~StudyQueue();
    StudyQueue(const StudyQueue&) = delete;
    StudyQueue& operator=(const StudyQueue&) = delete;

    /// Starts the threads; studies submitted before wait until then.
    void start();
    /// Whether fewer than `waitingLimit` studies wait: a guard on memory for the API to check
    /// before it records a new study, not an exact bound (checks and submissions may race).
    bool acceptsMore();
    /// Queues a study behind the others (ignored once stopping).
    void submit(StudyKind kind, std::int64_t id, Study study);
    /// removed: it was waiting and will never start. requested: it runs and was told to stop.
    /// unknown: this queue neither holds nor runs it.
    Cancellation cancel(StudyKind kind, std::int64_t id);
    /// Sleeps for `duration` or until stop() begins; returns false once stopping.
    bool pause(std::chrono::milliseconds duration);
    void stop();

  private:
    using Key = std::pair<StudyKind, std::int64_t>;
    struct Entry {
        Key key;
        Study study;
    };
    void work();
    static std::string describe(const Key& key);

    int threadCount_;
    std::size_t waitingLimit_;
    std::mutex mutex_;
    // Two, so that a study's notification cannot be taken by a sweep pausing on its runs.
    std::condition_variable queued_;  // a study was queued, or stopping began
    std::condition_variable stoppingBegan_;
    bool stopping_ = false;
    std::deque<Entry> waiting_;
    std::map<Key, std::shared_ptr<StudySignals>> running_;
    std::vector<std::thread> threads_;
};

}  // namespace graincal::service

#pragma once
// The queue limit, for everything a request queues runs with (POST /api/runs, POST
// /api/sweeps). It is checked and the runs are queued under one lock, so it holds exactly for
// this process however many requests arrive at once. A sweep is admitted while the queue is
// below the limit, whatever its size: its size has a limit of its own, and refusing every sweep
// larger than the queue limit would make those sweeps impossible.

#include <cstdint>
#include <mutex>

#include "graincal/store/store.hpp"

namespace graincal::service {

class RunAdmission {
  public:
    RunAdmission(db::Store& store, std::int64_t queueLimit);

    /// Calls `queue` and returns what it returns; throws ApiError 429 instead while the queue
    /// holds `queueLimit` runs.
    template <class Queue>
    auto admit(Queue queue) {
        std::lock_guard lock(mutex_);
        refuseWhileFull();
        return queue();
    }

  private:
    void refuseWhileFull();

    db::Store& store_;
    std::int64_t queueLimit_;
    std::mutex mutex_;
};

}  // namespace graincal::service

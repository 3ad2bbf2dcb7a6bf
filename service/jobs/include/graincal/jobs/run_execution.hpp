#pragma once
// One claimed run, from the laboratory call to the store's final word on it. The laboratory
// runs on the calling worker thread; its progress reaches the store at most once per interval
// (progress arrives far more often than anyone reads it, and every write takes the writer lock);
// its cancellation hook answers from two flags, so it costs nothing to poll; its packings are
// read from and kept in the store, so runs on the same packing generate it once.
//
// How a run ends:
//   the lab returns "status": "ok"          -> ok, with its result (even if a stop came late);
//   a cancel was requested                  -> cancelled, with what the run had reached;
//   the run passed its wall-time limit      -> failed, reason_code "timeout" in its result: the
//                                              cancellation hook turns true at the limit (for a
//                                              run on another rank it is sent there as a cancel),
//                                              and a failed run is never claimed again;
//   the server is shutting down             -> left running; the server re-queues it after the
//                                              workers stop, so the next start runs it again;
//   the lab returns "failed" or anything    -> failed, with the lab's reason;
//   the lab throws                          -> failed, with the exception's text as reason.

#include <atomic>
#include <chrono>

#include "graincal/jobs/run_backend.hpp"
#include "graincal/store/store.hpp"

namespace graincal::service {

/// Set from other threads while the run goes; read by the lab's cancellation hook.
struct RunSignals {
    std::atomic<bool> cancelRequested{false};  ///< DELETE /api/runs/{id}
    std::atomic<bool> interrupted{false};      ///< the server drains and the grace has passed
    std::atomic<bool> timedOut{false};  ///< set by the hook once the wall-time limit has passed
};

/// Never throws: a store that refuses the outcome is logged and the run is left to re-queueing.
void executeRun(db::Store& store, const RunBackend& laboratory, const db::RunRecord& run,
                RunSignals& signals, std::chrono::milliseconds progressInterval) noexcept;

}  // namespace graincal::service

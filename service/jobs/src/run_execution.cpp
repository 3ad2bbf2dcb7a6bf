#include "graincal/jobs/run_execution.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "graincal/jobs/log.hpp"
#include "graincal/lab/stored_packings.hpp"

namespace graincal::service {
namespace {

using Clock = std::chrono::steady_clock;

class ThrottledProgress {
  public:
    ThrottledProgress(db::Store& store, std::int64_t runId, std::chrono::milliseconds interval,
                      RunSignals& signals)
        : store_(store), runId_(runId), interval_(interval), signals_(signals) {}

    void report(const lab::LabProgress& progress) {
        const Clock::time_point now = Clock::now();
        if (lastWrite_ && now - *lastWrite_ < interval_) return;
        lastWrite_ = now;
        const double percent =
            std::isfinite(progress.percent) ? std::clamp(progress.percent, 0.0, 100.0) : 0.0;
        try {
            // The store's flag also carries a cancellation asked through another process.
            if (store_.updateRunProgress(runId_, percent, progress.phase)) {
                signals_.cancelRequested = true;
            }
        } catch (const std::exception& error) {
            logLine("run " + std::to_string(runId_) + ": progress not recorded: " + error.what());
        }
    }

  private:
    db::Store& store_;
    std::int64_t runId_;
    std::chrono::milliseconds interval_;
    RunSignals& signals_;
    std::optional<Clock::time_point> lastWrite_;
};

std::string failureReason(const nlohmann::json& result) {
    if (result.is_object() && result.contains("reason") && result["reason"].is_string()) {
        return result["reason"].get<std::string>();
    }
    return "the laboratory reported a failure without a reason";
}

bool reportsOk(const std::optional<nlohmann::json>& result) {
    return result && result->is_object() && result->value("status", nlohmann::json()) == "ok";
}

std::string dumpResult(const nlohmann::json& result) {
    return result.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// What the run reached, marked as given up at its limit: reason and reason_code as the lab's
// own refusals carry them, so a client tells a timeout from a physical failure by the code.
db::RunOutcome timedOutOutcome(const std::optional<nlohmann::json>& result,
                               std::chrono::milliseconds limit) {
    nlohmann::json marked = result && result->is_object() ? *result : nlohmann::json::object();
    const std::string reason = "the run passed its wall-time limit of " +
                               std::to_string(static_cast<double>(limit.count()) / 1000.0) +
                               " s and was stopped";
    marked["status"] = "failed";
    marked["reason"] = reason;
    marked["reason_code"] = "timeout";
    marked["wall_time_limit_s"] = static_cast<double>(limit.count()) / 1000.0;
    db::RunOutcome outcome;
    outcome.status = db::JobStatus::failed;
    outcome.resultJson = dumpResult(marked);
    outcome.failureReason = reason;
    return outcome;
}

// nullopt: leave the run running for re-queueing.
std::optional<db::RunOutcome> decideOutcome(const std::optional<nlohmann::json>& result,
                                            const std::string& thrown, const RunSignals& signals,
                                            std::optional<std::chrono::milliseconds> limit) {
    db::RunOutcome outcome;
    if (result) outcome.resultJson = dumpResult(*result);
    if (reportsOk(result)) {
        outcome.status = db::JobStatus::ok;
    } else if (signals.timedOut && limit && !signals.cancelRequested) {
        return timedOutOutcome(result, *limit);
    } else if (signals.cancelRequested) {
        outcome.status = db::JobStatus::cancelled;
        outcome.failureReason = "cancelled on request";
    } else if (signals.interrupted) {
        return std::nullopt;
    } else {
        outcome.status = db::JobStatus::failed;
        outcome.failureReason = result ? failureReason(*result) : thrown;
    }
    return outcome;
}

}  // namespace

void executeRun(db::Store& store, const RunBackend& laboratory, const db::RunRecord& run,
                RunSignals& signals, std::chrono::milliseconds progressInterval) noexcept {
    const Clock::time_point started = Clock::now();
    ThrottledProgress progress(store, run.id, progressInterval, signals);
    lab::LabHooks hooks;
    hooks.progress = [&progress](const lab::LabProgress& update) { progress.report(update); };
    std::optional<std::chrono::milliseconds> limit;
    if (laboratory.wallTimeLimit) {
        try {
            limit = laboratory.wallTimeLimit(nlohmann::json::parse(run.specJson));
        } catch (const std::exception& error) {
            logLine("run " + std::to_string(run.id) + ": no wall-time limit: " + error.what());
        }
    }
    const std::optional<Clock::time_point> deadline =
        limit ? std::optional(started + *limit) : std::nullopt;
    hooks.cancelled = [&signals, deadline] {
        if (deadline && !signals.timedOut && Clock::now() > *deadline) signals.timedOut = true;
        return signals.cancelRequested || signals.interrupted || signals.timedOut;
    };
    // Packings are shared through the store by every run that needs the same one.
    lab::usePackingStore(hooks, store, laboratory.engineVersion, logLine);

    std::optional<nlohmann::json> result;
    std::string thrown;
    try {
        result = laboratory.run(nlohmann::json::parse(run.specJson), hooks);
    } catch (const std::exception& error) {
        thrown = std::string("the laboratory threw: ") + error.what();
    } catch (...) {
        thrown = "the laboratory threw something that is not an exception";
    }

    try {
        std::optional<db::RunOutcome> outcome = decideOutcome(result, thrown, signals, limit);
        if (signals.timedOut && outcome && outcome->status == db::JobStatus::failed) {
            logLine("run " + std::to_string(run.id) + " stopped at its wall-time limit");
        }
        if (!outcome) {
            logLine("run " + std::to_string(run.id) + " interrupted by the shutdown; it stays " +
                    "for the next start");
            return;
        }
        outcome->wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
        const db::RunRecording recording = store.finishRun(run.id, *outcome);
        if (!recording.recorded) {
            logLine("run " + std::to_string(run.id) + " finished " +
                    std::string(db::statusName(outcome->status)) +
                    "; the store cannot write now, so its outcome is kept " +
                    (recording.spilled ? "in memory and in " + store.health().spillFile.string()
                                       : std::string("in memory only")) +
                    " and recorded once it can: " + recording.cause);
        }
    } catch (const std::exception& error) {
        logLine("run " + std::to_string(run.id) + ": outcome not recorded: " + error.what());
    }
}

}  // namespace graincal::service

#include "graincal/jobs/run_execution.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "graincal/jobs/log.hpp"
#include "graincal/lab/stored_packings.hpp"

namespace graincal::server {
namespace {

using Clock = std::chrono::steady_clock;

class ThrottledProgress {
  public:
    ThrottledProgress(db::Store& store, std::int64_t runId, std::chrono::milliseconds interval,
                      RunSignals& signals)
        : store_(store), runId_(runId), interval_(interval), signals_(signals) {}

    void report(const service::LabProgress& progress) {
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

// nullopt: leave the run running for re-queueing.
std::optional<db::RunOutcome> decideOutcome(const std::optional<nlohmann::json>& result,
                                            const std::string& thrown, const RunSignals& signals) {
    db::RunOutcome outcome;
    if (result) {
        outcome.resultJson = result->dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    }
    if (reportsOk(result)) {
        outcome.status = db::JobStatus::ok;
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
    service::LabHooks hooks;
    hooks.progress = [&progress](const service::LabProgress& update) { progress.report(update); };
    hooks.cancelled = [&signals] { return signals.cancelRequested || signals.interrupted; };
    // Packings are shared through the store by every run that needs the same one.
    service::usePackingStore(hooks, store, laboratory.engineVersion, logLine);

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
        std::optional<db::RunOutcome> outcome = decideOutcome(result, thrown, signals);
        if (!outcome) {
            logLine("run " + std::to_string(run.id) + " interrupted by the shutdown; it stays " +
                    "for the next start");
            return;
        }
        outcome->wallSeconds = std::chrono::duration<double>(Clock::now() - started).count();
        store.finishRun(run.id, *outcome);
    } catch (const std::exception& error) {
        logLine("run " + std::to_string(run.id) + ": outcome not recorded: " + error.what());
    }
}

}  // namespace graincal::server

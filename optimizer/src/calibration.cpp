// calibrate(): the loop of initial design, surrogate search and DEM verification. The models and
// searches it drives live in calibration_surrogate, calibration_search and
// calibration_objective; its dealings with the laboratory in calibration_measurements; the
// verdict and the words in calibration_verdict and calibration_explanation.

#include "graincal/optimizer/calibration.hpp"

#include <algorithm>
#include <cmath>

#include "calibration_campaign.hpp"

namespace graincal::optimizer {

std::string_view toString(CalibrationStatus status) {
    switch (status) {
        case CalibrationStatus::Converged:
            return "converged";
        case CalibrationStatus::Infeasible:
            return "infeasible";
        case CalibrationStatus::BudgetExhausted:
            return "budget_exhausted";
        case CalibrationStatus::Cancelled:
            return "cancelled";
    }
    return "unknown";
}

namespace detail {

Campaign::Campaign(const CalibrationRequest& request, VirtualLaboratory& laboratory,
                   const std::function<void(const CalibrationProgress&)>& progress,
                   const std::function<bool()>& cancelled)
    : request_(request),
      laboratory_(laboratory),
      progress_(progress),
      cancelled_(cancelled),
      start_(std::chrono::steady_clock::now()),
      targets_(targetSpecs(request)),
      space_(request.bounds) {
    for (const TargetSpec& t : targets_)
        weights_.push_back(t.weight);
    for (Measurement& m : laboratory_.known())
        data_.push_back(std::move(m));
}

bool Campaign::mayAddPackings(const Verification& v) const {
    const int runs = *std::min_element(v.count.begin(), v.count.end());
    return runs < kMaxReplicateBlocks * request_.budget.replicates &&
           missMayBeNoise(targets_, v, kNoiseStandardErrors);
}

void Campaign::addPackings(std::size_t index) {
    const Verification& v = verifications_[index];
    std::uint64_t lastSeed = 0;
    for (const Measurement& m : v.runs)
        lastSeed = std::max(lastSeed, m.request.seed);
    std::vector<MeasurementRequest> requests;
    for (int k = 1; k <= request_.budget.replicates; ++k)
        requests.push_back({v.parameters, reference(), lastSeed + static_cast<std::uint64_t>(k)});
    std::vector<Measurement> runs = v.runs;
    for (Measurement& m : measure(requests))
        runs.push_back(std::move(m));
    verifications_[index] = summarise(targets_, v.parameters, v.predicted, std::move(runs));
    best_.reset();
    for (std::size_t i = 0; i < verifications_.size(); ++i)
        consider(i);
}

void Campaign::consider(std::size_t index) {
    const Verification& v = verifications_[index];
    if (!std::isfinite(v.error)) return;
    if (!best_ || better(v, verifications_[*best_], request_.budget.replicates)) best_ = index;
}

void Campaign::report(const std::string& phase) const {
    if (!progress_) return;
    CalibrationProgress p;
    p.phase = phase;
    p.runsDone = runsUsed_;
    p.bestError = best_ ? verifications_[*best_].error : -1.0;
    p.iteration = iterations_;
    progress_(p);
}

std::optional<std::size_t> Campaign::settledOn(const Surrogate& surrogate,
                                               const ParticleParameters& answer) const {
    const std::vector<double> next = surrogate.predict(answer, reference());
    for (std::size_t i = 0; i < verifications_.size(); ++i) {
        const Verification& v = verifications_[i];
        const std::vector<double> there = surrogate.predict(v.parameters, reference());
        bool close = true;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (!calibrated(targets_[t])) continue;
            const double change =
                targets_[t].kind == TargetKind::Modulus
                    ? std::abs(std::log(next[t] / there[t])) / std::log1p(targets_[t].tolerance)
                    : std::abs(next[t] - there[t]) / targets_[t].tolerance;
            close = close && change < kSettledFraction;
        }
        if (close) return i;
    }
    return std::nullopt;
}

CalibrationResult Campaign::run() {
    if (cancelled()) return verdict(StopReason::Cancelled, std::nullopt);
    adoptKnownVerifications();
    if (best_ && verifications_[*best_].allWithin) {
        report("done");
        return verdict(StopReason::Converged, std::nullopt);
    }
    runInitialDesign();

    std::optional<SurrogateAnswer> last;
    StopReason stop = StopReason::IterationLimit;
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        if (cancelled()) {
            stop = StopReason::Cancelled;
            break;
        }
        if (seconds() >= request_.budget.maxSeconds) {
            stop = StopReason::TimeBudget;
            break;
        }
        report("surrogate search");
        const Surrogate surrogate(targets_, data_, reference());
        last = searchAnswer(surrogate, targets_, weights_, space_, reference(), searchStarts());
        const std::optional<std::size_t> settled = settledOn(surrogate, last->parameters);
        if (settled && remainingRuns() > 0 && mayAddPackings(verifications_[*settled])) {
            report("verification");
            addPackings(*settled);
            ++iterations_;
            if (verifications_[*settled].allWithin) {
                stop = StopReason::Converged;
                break;
            }
            continue;
        }
        if (settled) {
            const Verification& there = verifications_[*settled];
            const bool failedThere = !there.failure.empty() && !std::isfinite(there.error);
            stop = failedThere ? StopReason::LaboratoryFailed : StopReason::Settled;
            break;
        }
        if (remainingRuns() <= 0) {
            stop = StopReason::RunBudget;
            break;
        }
        if (cancelled()) {
            stop = StopReason::Cancelled;
            break;
        }
        report("verification");
        std::vector<MeasurementRequest> requests;
        for (int seed = 1; seed <= request_.budget.replicates; ++seed)
            requests.push_back({last->parameters, reference(), static_cast<std::uint64_t>(seed)});
        verifications_.push_back(
            summarise(targets_, last->parameters, last->predicted, measure(requests)));
        ++iterations_;
        const Verification& v = verifications_.back();
        consider(verifications_.size() - 1);
        if (v.allWithin) {
            stop = StopReason::Converged;
            break;
        }
    }
    if (stop != StopReason::Converged && stop != StopReason::Cancelled && remainingRuns() <= 0 &&
        stop != StopReason::Settled)
        stop = StopReason::RunBudget;
    report("done");
    return verdict(stop, last);
}

}  // namespace detail

CalibrationResult calibrate(const CalibrationRequest& request, VirtualLaboratory& laboratory,
                            const std::function<void(const CalibrationProgress&)>& progress,
                            const std::function<bool()>& cancelled) {
    validateCalibrationRequest(request);
    detail::Campaign campaign(request, laboratory, progress, cancelled);
    return campaign.run();
}

}  // namespace graincal::optimizer

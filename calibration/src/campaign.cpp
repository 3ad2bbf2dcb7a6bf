// calibrate(): the campaign's loop of initial design, surrogate search and DEM verification,
// until the answer converges, settles, runs out of budget or is cancelled. What it decides on
// the way — when to stop, how many packings a point deserves, which targets to give up and what
// to verify next — is its policy (campaign_policy.cpp); the models and searches it drives are in
// surrogate.cpp, search.cpp and objective.cpp; its dealings with the laboratory in
// measurements.cpp; the result and its words in verdict.cpp and explanation.cpp.

#include "graincal/calibration/calibration.hpp"

#include <algorithm>
#include <cmath>

#include "campaign.hpp"

namespace graincal::optimizer {

namespace detail {

Campaign::Campaign(const CalibrationRequest& request, MeasurementSource& laboratory,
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
    setRelaxed(std::vector<bool>(targets_.size(), false));
    for (Measurement& m : laboratory_.known())
        data_.push_back(std::move(m));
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

const Verification& Campaign::verify(const SurrogateAnswer& answer) {
    std::vector<MeasurementRequest> requests;
    for (int seed = 1; seed <= request_.budget.replicates; ++seed)
        requests.push_back({answer.parameters, reference(), static_cast<std::uint64_t>(seed)});
    verifications_.push_back(
        summarise(targets_, answer.parameters, answer.predicted, measure(requests)));
    ++iterations_;
    consider(verifications_.size() - 1);
    return verifications_.back();
}

void Campaign::addPackings(std::size_t index, int count) {
    const Verification& v = verifications_[index];
    std::uint64_t lastSeed = 0;
    for (const Measurement& m : v.runs)
        lastSeed = std::max(lastSeed, m.request.seed);
    std::vector<MeasurementRequest> requests;
    for (int k = 1; k <= count; ++k)
        requests.push_back({v.parameters, reference(), lastSeed + static_cast<std::uint64_t>(k)});
    std::vector<Measurement> runs = v.runs;
    for (Measurement& m : measure(requests))
        runs.push_back(std::move(m));
    verifications_[index] = summarise(targets_, v.parameters, v.predicted, std::move(runs));
    best_.reset();
    for (std::size_t i = 0; i < verifications_.size(); ++i)
        consider(i);
}

CalibrationResult Campaign::run() {
    if (cancelled()) return verdict(StopReason::Cancelled, std::nullopt);
    adoptKnownVerifications();
    if (best_ && settledWithin(verifications_[*best_])) {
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
        relaxConflictingTargets(surrogate, *last);
        const std::optional<std::size_t> settled = settledOn(surrogate, last->parameters);
        const int packings = settled ? packingsToAdd(verifications_[*settled]) : 0;
        if (packings > 0) {
            report("verification");
            addPackings(*settled, packings);
            ++iterations_;
            if (settledWithin(verifications_[*settled])) {
                stop = StopReason::Converged;
                break;
            }
            if (settledWithin(verifications_[*settled], true)) {
                if (challenged_ || remainingRuns() <= 0) {
                    stop = StopReason::Converged;
                    break;
                }
                challengeNext_ = *settled;
            }
            continue;
        }
        const std::optional<std::size_t> challenge = challengeNext_ ? challengeNext_ : settled;
        challengeNext_.reset();
        if (challenge && !challenged_ && remainingRuns() > 0 &&
            !settledWithin(verifications_[*challenge])) {
            // Settled on a miss, or met only the kept targets: before conceding the rest, DEM at
            // the other end of the trade-off.
            challenged_ = true;
            if (const std::optional<SurrogateAnswer> other =
                    otherEndOfTradeOff(surrogate, verifications_[*challenge])) {
                report("verification");
                if (settledWithin(verify(*other))) {
                    stop = StopReason::Converged;
                    break;
                }
                continue;
            }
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
        const Verification& v = verify(*last);
        if (settledWithin(v)) {
            stop = StopReason::Converged;
            break;
        }
        if (settledWithin(v, true)) {
            // The kept targets are met; the relaxed ones are conceded only once the other end
            // of the trade-off has been verified too (on the refitted surrogate, next round).
            if (challenged_ || remainingRuns() <= 0) {
                stop = StopReason::Converged;
                break;
            }
            challengeNext_ = verifications_.size() - 1;
        }
    }
    if (stop != StopReason::Converged && stop != StopReason::Cancelled && remainingRuns() <= 0 &&
        stop != StopReason::Settled)
        stop = StopReason::RunBudget;
    report("done");
    return verdict(stop, last);
}

}  // namespace detail

CalibrationResult calibrate(const CalibrationRequest& request, MeasurementSource& laboratory,
                            const std::function<void(const CalibrationProgress&)>& progress,
                            const std::function<bool()>& cancelled) {
    validateCalibrationRequest(request);
    detail::Campaign campaign(request, laboratory, progress, cancelled);
    return campaign.run();
}

}  // namespace graincal::optimizer

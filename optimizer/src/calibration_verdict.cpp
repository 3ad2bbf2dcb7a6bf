// The end of a calibration: the final surrogate, the reachable range of every target, the
// status (converged, infeasible, out of budget, cancelled), the outcomes and the explanation.

#include <cmath>
#include <limits>

#include "calibration_campaign.hpp"

namespace graincal::optimizer::detail {

namespace {

bool reachable(const TargetSpec& t, const TargetRange& range) {
    if (t.kind == TargetKind::Modulus) {
        return t.value * (1.0 - t.tolerance) <= range.max &&
               t.value * (1.0 + t.tolerance) >= range.min;
    }
    return t.value - t.tolerance <= range.max && t.value + t.tolerance >= range.min;
}

}  // namespace

std::vector<TargetRange> Campaign::reachableRanges(const Surrogate& surrogate) const {
    std::vector<TargetRange> ranges;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        TargetRange range = surrogateRange(surrogate, t, space_, reference());
        // Joined with what was observed inside the bounds at the reference stress (replicate
        // means per point), so the verdict rests on DEM where DEM has been.
        for (const Verification& v : verifications_) {
            if (v.count[t] == 0 || !space_.contains(v.parameters, 1e-6)) continue;
            if (v.mean[t] < range.min) {
                range.min = v.mean[t];
                range.argMin = v.parameters;
            }
            if (v.mean[t] > range.max) {
                range.max = v.mean[t];
                range.argMax = v.parameters;
            }
        }
        ranges.push_back(range);
    }
    return ranges;
}

CalibrationResult Campaign::verdict(StopReason stop, const std::optional<SurrogateAnswer>& last) {
    const Surrogate surrogate(targets_, data_, reference());
    const std::vector<TargetRange> ranges = reachableRanges(surrogate);
    const SurrogateAnswer final =
        searchAnswer(surrogate, targets_, weights_, space_, reference(), searchStarts());

    CalibrationResult result;
    result.runsUsed = runsUsed_;
    result.runsFromCache = runsFromCache_;
    result.iterations = iterations_;
    result.weightedError = std::numeric_limits<double>::quiet_NaN();
    result.stiffnessExponent = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (targets_[t].kind == TargetKind::Modulus)
            result.stiffnessExponent = surrogate.target(t).stressExponent();
    }

    bool allReachable = true;
    bool conflict = false;
    for (std::size_t t = 0; t < targets_.size(); ++t)
        allReachable =
            allReachable && (!calibrated(targets_[t]) || reachable(targets_[t], ranges[t]));
    if (allReachable) {
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            if (!calibrated(targets_[t])) continue;
            conflict = conflict || std::abs(normalisedError(targets_[t], final.predicted[t])) >
                                       conflictMargin(surrogate, t);
        }
        // Targets given up during the search conflicted with the surrogate of that time.
        conflict = conflict || anyRelaxed();
    }

    const Verification* answer = best_ ? &verifications_[*best_] : nullptr;
    // The search settled on a verified answer that meets some targets and misses the others by
    // more than their tolerance plus two standard errors of the replicate mean (so not by
    // noise), after the other end of the trade-off was tried: those targets conflict with the
    // rest, though the surrogate's margin alone did not say so.
    std::vector<bool> givenUp = relaxed_;
    if (allReachable && !conflict && answer && stop == StopReason::Settled) {
        bool anyMet = false;
        bool anyMissed = false;
        bool missesAreReal = true;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            const TargetSpec& spec = targets_[t];
            if (!calibrated(spec)) continue;
            const int count = answer->count[t];
            if (count > 0 && withinTolerance(spec, answer->mean[t])) {
                anyMet = true;
                continue;
            }
            anyMissed = true;
            if (count < 2) {
                missesAreReal = false;
                continue;
            }
            const double scatter = spec.kind == TargetKind::Modulus
                                       ? answer->scatter[t] / answer->mean[t]
                                       : answer->scatter[t];
            const double beyond =
                spec.tolerance + kNoiseStandardErrors * scatter / std::sqrt(count);
            missesAreReal =
                missesAreReal && std::abs(reportedError(spec, answer->mean[t])) > beyond;
            givenUp[t] = true;
        }
        conflict = anyMet && anyMissed && missesAreReal;
        if (!conflict) givenUp = relaxed_;
    }
    if (answer) {
        result.parameters = answer->parameters;
        result.verification = answer->runs;
        result.weightedError = answer->error;
    } else {
        result.parameters = last ? last->parameters : final.parameters;
    }
    std::vector<double> predicted = answer ? answer->predicted : std::vector<double>{};
    if (predicted.empty()) {
        // An answer adopted from known(): what the surrogate would have said without its runs.
        std::vector<Measurement> others;
        for (const Measurement& m : data_) {
            if (!sameParameters(m.request.parameters, result.parameters)) others.push_back(m);
        }
        predicted =
            Surrogate(targets_, others, reference()).predict(result.parameters, reference());
    }
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        TargetOutcome o;
        o.name = targets_[t].name;
        o.target = targets_[t].value;
        o.tolerance = targets_[t].tolerance;
        o.predicted = predicted[t];
        o.verified = std::numeric_limits<double>::quiet_NaN();
        o.error = std::numeric_limits<double>::quiet_NaN();
        if (answer && answer->count[t] > 0) {
            o.verified = answer->mean[t];
            o.scatter = answer->scatter[t];
            o.verifiedRuns = answer->count[t];
            o.error = reportedError(targets_[t], o.verified);
            o.withinTolerance = withinTolerance(targets_[t], o.verified);
        }
        o.reachable = reachable(targets_[t], ranges[t]);
        o.reachableMin = ranges[t].min;
        o.reachableMax = ranges[t].max;
        o.relaxed = allReachable && givenUp[t];
        result.targets.push_back(o);
    }

    if (stop == StopReason::Cancelled) {
        result.status = CalibrationStatus::Cancelled;
    } else if (answer && answer->allWithin) {
        result.status = CalibrationStatus::Converged;
    } else if (answer && (!allReachable || conflict)) {
        result.status = CalibrationStatus::Infeasible;
    } else {
        result.status = CalibrationStatus::BudgetExhausted;
    }

    std::vector<SurrogateAnswer> alone;
    if (conflict && result.status == CalibrationStatus::Infeasible) {
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            std::vector<double> w(targets_.size(), 0.0);
            w[t] = 1.0;
            alone.push_back(searchAnswer(surrogate, targets_, w, space_, reference(), {}));
        }
    }
    result.wallSeconds = seconds();
    ExplanationInput in;
    in.request = &request_;
    in.targets = targets_;
    in.space = &space_;
    in.surrogate = &surrogate;
    in.result = &result;
    in.ranges = ranges;
    in.alone = alone;
    in.conflict = conflict && result.status == CalibrationStatus::Infeasible;
    in.stop = stop;
    if (stop == StopReason::LaboratoryFailed && !verifications_.empty())
        in.laboratoryFailure = verifications_.back().failure;
    result.explanation = explainCalibration(in);
    return result;
}

}  // namespace graincal::optimizer::detail

// The end of a calibration: the final surrogate, the reachable range of every target, the
// verdict of each target's verified mean, the intervals, the status (converged, infeasible,
// unsettled, out of budget, cancelled) with its evidence, the outcomes and the explanation.

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign.hpp"
#include "intervals.hpp"

namespace graincal::calibration::detail {

namespace {

bool reachable(const TargetSpec& t, const TargetRange& range) {
    if (isModulus(t.kind)) {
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

std::vector<CandidateEvidence> Campaign::nearestCandidates() const {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < verifications_.size(); ++i) {
        if (std::isfinite(verifications_[i].error)) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return better(verifications_[a], verifications_[b]);
    });
    order.resize(std::min<std::size_t>(order.size(), kEvidenceCandidates));
    std::vector<CandidateEvidence> out;
    for (const std::size_t i : order) {
        const Verification& v = verifications_[i];
        out.push_back(
            {v.parameters, v.mean, judge(v), *std::min_element(v.count.begin(), v.count.end())});
    }
    return out;
}

CalibrationResult Campaign::verdict(StopReason stop, const std::optional<SurrogateAnswer>& last) {
    if (!model_) refit();
    const Surrogate& surrogate = *model_;
    const std::vector<TargetRange> ranges = reachableRanges(surrogate);
    const SurrogateAnswer final =
        searchAnswer(surrogate, targets_, weights_, space_, reference(), searchStarts());

    CalibrationResult result;
    result.runsUsed = runsUsed_;
    result.runsFromCache = runsFromCache_;
    result.oedometerRuns = oedometerRuns_;
    result.study = studySpend_;
    result.small = smallSpend_;
    result.studyRunEquivalents = studySpend_.runs + smallSpend_.runs * smallCostRatio();
    result.iterations = iterations_;
    result.verdictLevel = kVerdictLevel;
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
                                       conflictMargin(t, final.parameters);
        }
        // Targets given up during the search conflicted with the surrogate of that time.
        conflict = conflict || anyRelaxed();
    }

    const Verification* answer = best_ ? &verifications_[*best_] : nullptr;
    const std::vector<TargetVerdict> verdicts =
        answer ? judge(*answer) : std::vector<TargetVerdict>{};
    // The search settled on a verified answer that meets some targets and misses the others by
    // more than their scatter allows (settled outside), after the other end of the trade-off was
    // tried: those targets conflict with the rest, though the surrogate's margin alone did not
    // say so.
    std::vector<bool> givenUp = relaxed_;
    if (allReachable && !conflict && answer && stop == StopReason::Settled) {
        bool anyMet = false;
        bool anyMissed = false;
        bool missesAreReal = true;
        for (std::size_t t = 0; t < targets_.size(); ++t) {
            const TargetSpec& spec = targets_[t];
            if (!calibrated(spec)) continue;
            if (answer->count[t] > 0 && withinTolerance(spec, answer->mean[t])) {
                anyMet = true;
                continue;
            }
            anyMissed = true;
            missesAreReal = missesAreReal && verdicts[t].settled == Settlement::Outside;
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
        if (answer) o.verdict = verdicts[t];
        if (answer && answer->count[t] > 0) {
            o.verified = answer->mean[t];
            o.scatter = answer->scatter[t];
            o.verifiedRuns = answer->count[t];
            o.error = reportedError(targets_[t], o.verified);
            o.withinTolerance = withinTolerance(targets_[t], o.verified);
        } else {
            o.verdict.standardError = std::numeric_limits<double>::quiet_NaN();
            o.verdict.replicatesToSettle = -1;
            o.verdict.grainsFactorToSettle = std::numeric_limits<double>::quiet_NaN();
        }
        o.reachable = reachable(targets_[t], ranges[t]);
        o.reachableMin = ranges[t].min;
        o.reachableMax = ranges[t].max;
        o.relaxed = allReachable && givenUp[t];
        o.calibrated = calibrated(targets_[t]);
        result.targets.push_back(o);
    }

    // The region for every calibrated target; when that is empty and targets were given up, the
    // intervals are those of the targets kept.
    UncertaintyInput region;
    region.surrogate = &surrogate;
    region.targets = targets_;
    region.space = &space_;
    region.confiningPa = reference();
    region.level = kIntervalLevel;
    region.answer = result.parameters;
    region.extra = {final.parameters, result.parameters};
    for (const TargetSpec& t : targets_)
        region.include.push_back(calibrated(t));
    result.uncertainty = computeUncertainty(region);
    const bool regionEmpty = result.uncertainty.regionEmpty;
    if (regionEmpty && std::find(givenUp.begin(), givenUp.end(), true) != givenUp.end()) {
        for (std::size_t t = 0; t < targets_.size(); ++t)
            region.include[t] = calibrated(targets_[t]) && !(allReachable && givenUp[t]);
        result.uncertainty = computeUncertainty(region);
    }

    // Infeasible only on DEM evidence: nothing in the bounds is plausible, and every one of the
    // nearest verified candidates misses some target by more than its scatter allows.
    const std::vector<CandidateEvidence> candidates = nearestCandidates();
    bool provedOutside = regionEmpty && !candidates.empty();
    for (const CandidateEvidence& c : candidates) {
        bool outside = false;
        for (std::size_t t = 0; t < targets_.size(); ++t)
            outside = outside ||
                      (calibrated(targets_[t]) && c.verdicts[t].settled == Settlement::Outside);
        provedOutside = provedOutside && outside;
    }
    bool noneOutside = answer != nullptr;
    bool anyUnsettled = false;
    for (std::size_t t = 0; t < targets_.size() && answer; ++t) {
        if (!calibrated(targets_[t])) continue;
        noneOutside = noneOutside && verdicts[t].settled != Settlement::Outside;
        anyUnsettled = anyUnsettled || verdicts[t].settled == Settlement::Unsettled;
    }

    if (stop == StopReason::Cancelled) {
        result.status = CalibrationStatus::Cancelled;
    } else if (stop == StopReason::DefinitionNotMeasured) {
        result.status = CalibrationStatus::Unmeasurable;
    } else if (answer && settledWithin(*answer)) {
        result.status = CalibrationStatus::Converged;
    } else if (provedOutside) {
        result.status = CalibrationStatus::Infeasible;
        result.evidence = candidates;
        // Reachable one by one, not together.
        if (allReachable) conflict = true;
    } else if (noneOutside && anyUnsettled) {
        result.status = CalibrationStatus::Unsettled;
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
    result.stop = stop;
    ExplanationInput in;
    in.request = &request_;
    in.targets = targets_;
    in.space = &space_;
    in.surrogate = &surrogate;
    in.result = &result;
    in.ranges = ranges;
    in.alone = alone;
    in.conflict = conflict && result.status == CalibrationStatus::Infeasible;
    if (stop == StopReason::LaboratoryFailed && !verifications_.empty())
        in.laboratoryFailure = verifications_.back().failure;
    if (stop == StopReason::DefinitionNotMeasured) in.unmeasured = unmeasured_;
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        TargetOutcome& o = result.targets[t];
        if (!o.reachable && o.calibrated) o.remedy = remedyFor(in, t);
        if (!alone.empty() && o.calibrated) o.alone = alone[t].parameters;
    }
    if (in.conflict && !alone.empty()) result.conflict = conflictAccount(in);
    result.wallSeconds = seconds();
    result.explanation = explainCalibration(in);
    return result;
}

}  // namespace graincal::calibration::detail

// The explanation's sentences about uncertainty: the intervals and what pins each parameter,
// the targets the packings' scatter leaves unsettled and what would settle them, and the DEM
// evidence behind a verdict of infeasibility. Each is made from the result's fields.

#include <cmath>
#include <string>
#include <vector>

#include "explanation.hpp"

namespace graincal::calibration::detail {

namespace {

const TargetSpec* specNamed(const ExplanationInput& in, const std::string& name) {
    for (const TargetSpec& t : in.targets) {
        if (t.name == name) return &t;
    }
    return nullptr;
}

std::string parameterSymbol(Parameter p) {
    switch (p) {
        case Parameter::Friction:
            return "φ_μ";
        case Parameter::Modulus:
            return "E_p";
        case Parameter::Poisson:
            return "ν_p";
        case Parameter::Rolling:
            return "μ_r";
    }
    return "?";
}

std::string parameterText(Parameter p, double value) {
    switch (p) {
        case Parameter::Friction:
            return format("%.1f°", value);
        case Parameter::Modulus:
            return describeModulus(value);
        default:
            return format("%.3g", value);
    }
}

std::string stepText(Parameter p) {
    switch (p) {
        case Parameter::Friction:
            return "1°";
        case Parameter::Modulus:
            return "10 %";
        default:
            return "0.01";
    }
}

std::string uncertaintyOf(const TargetSpec& t, double standardError) {
    return describeDifference(t, standardError);
}

}  // namespace

std::string intervalsSentence(const ExplanationInput& in) {
    const CalibrationUncertainty& u = in.result->uncertainty;
    const std::string level = format("%.0f %%", 100.0 * u.level);
    if (u.regionEmpty)
        return "At " + level +
               ", no parameters within the bounds are expected to meet every target.";
    std::vector<std::string> parts;
    for (const ParameterInterval& interval : u.intervals) {
        if (!interval.free) continue;
        std::string part = parameterSymbol(interval.parameter) + " " +
                           parameterText(interval.parameter, interval.lower) + " to " +
                           parameterText(interval.parameter, interval.upper);
        part += interval.parameter == Parameter::Modulus
                    ? " (a factor of " + format("%.2g", interval.ratio) + ")"
                    : " (" + parameterText(interval.parameter, interval.width) + " wide)";
        if (interval.atLowerBound || interval.atUpperBound) {
            part += std::string(", cut by the ") +
                    (interval.atLowerBound && interval.atUpperBound ? "bounds"
                     : interval.atLowerBound                        ? "lower bound"
                                                                    : "upper bound") +
                    ": not identified by these targets " +
                    (interval.atLowerBound && interval.atUpperBound ? "anywhere in the bounds"
                     : interval.atLowerBound
                         ? "below " + parameterText(interval.parameter, interval.upper)
                         : "above " + parameterText(interval.parameter, interval.lower));
            if (!interval.wouldPin.empty()) {
                part += " (";
                for (std::size_t k = 0; k < interval.wouldPin.size(); ++k) {
                    if (k > 0) part += k + 1 == interval.wouldPin.size() ? " or " : ", ";
                    part += interval.wouldPin[k];
                }
                part += " as a target would pin it)";
            }
        }
        if (const TargetSpec* t = specNamed(in, interval.pinnedBy)) {
            for (const Sensitivity& s : u.sensitivities) {
                if (s.parameter != interval.parameter || s.target != interval.pinnedBy) continue;
                part += ", pinned by " + describeTarget(*t) + " (" +
                        format("%.2g", std::abs(s.tolerancesPerStep)) + " tolerances per " +
                        stepText(interval.parameter) + ")";
            }
        }
        parts.push_back(part);
    }
    std::string text = "At " + level + ", the parameters whose expected responses meet ";
    text += u.targets.size() == 1 ? "the target" : "every target kept";
    if (parts.empty()) {
        text += " are the fixed ones";
    } else {
        text += " lie in ";
        for (std::size_t i = 0; i < parts.size(); ++i) {
            if (i > 0) text += i + 1 == parts.size() ? "; and " : "; ";
            text += parts[i];
        }
    }
    text += "; the most probable point is " + describeParameters(u.best) + " (" +
            format("%.0f %%", 100.0 * u.bestProbability) + " that every target is met)";
    if (!u.answerInside) text += ", and the verified answer lies outside that region";
    return text + ".";
}

std::string unsettledSentence(const ExplanationInput& in) {
    const CalibrationResult& r = *in.result;
    std::vector<std::string> parts;
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        const TargetSpec& t = in.targets[i];
        const TargetOutcome& o = r.targets[i];
        if (!calibrated(t) || o.verdict.settled != Settlement::Unsettled) continue;
        std::string part =
            describeTarget(t) + " (" +
            (o.verifiedRuns > 0 ? describeValue(t, o.verified) + " ± " +
                                      uncertaintyOf(t, o.verdict.standardError) + " standard error"
                                : "not verified") +
            ")";
        if (o.verdict.replicatesToSettle > 0) {
            part +=
                ": " + std::to_string(o.verdict.replicatesToSettle) + " replicates would settle it";
            if (std::isfinite(o.verdict.grainsFactorToSettle))
                part += ", or " + format("%.2g", o.verdict.grainsFactorToSettle) +
                        " times the grains per sample with " +
                        plural(o.verifiedRuns, "replicate", "replicates");
        } else {
            part +=
                ": its mean sits on the edge of the tolerance, where no number of replicates "
                "settles it";
        }
        parts.push_back(part);
    }
    std::string text = "the packings scatter too much to settle ";
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i > 0) text += "; ";
        text += parts[i];
    }
    return text + " at " + format("%.0f %%", 100.0 * r.verdictLevel) +
           " with what the budget has left";
}

std::string evidenceSentence(const ExplanationInput& in) {
    const CalibrationResult& r = *in.result;
    std::string text = "DEM at the nearest candidates misses by more than the scatter allows: ";
    for (std::size_t c = 0; c < r.evidence.size(); ++c) {
        const CandidateEvidence& e = r.evidence[c];
        if (c > 0) text += "; ";
        text += "at " + describeParameters(e.parameters);
        std::vector<std::string> misses;
        for (std::size_t i = 0; i < in.targets.size(); ++i) {
            const TargetSpec& t = in.targets[i];
            if (!calibrated(t) || e.verdicts[i].settled != Settlement::Outside) continue;
            misses.push_back(describeTarget(t) + " " + describeValue(t, e.mean[i]) + " ± " +
                             uncertaintyOf(t, e.verdicts[i].standardError) + " against " +
                             describeValue(t, t.value));
        }
        for (const std::string& m : misses)
            text += ", " + m;
        text += " (" + plural(e.replicates, "packing", "packings") + ")";
    }
    return text + ".";
}

}  // namespace graincal::calibration::detail

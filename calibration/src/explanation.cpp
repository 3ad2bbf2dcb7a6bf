#include "explanation.hpp"

#include "graincal/contract/calibration_request_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace graincal::calibration::detail {

namespace {

// A parameter within this fraction of its range from a bound counts as sitting on it.
constexpr double kOnBound = 1e-3;
// A change of a target by less than this many tolerances does not matter.
constexpr double kMatters = 0.25;
// The study's ceiling for smooth spheres in plane strain (SPEC §3), quoted, not used to decide.
constexpr double kSmoothSphereCeilingDeg = 42.0;
/// The default upper end of bounds.friction_deg, as the request table declares it: as rough as
/// grains get.
double maxFrictionDeg() {
    static const double deg = contract::detail::calibrationRequestTable()
                                  .row("/bounds/friction_deg")
                                  .fallback.at({})
                                  ->at(1)
                                  .get<double>();
    return deg;
}

std::string modulusText(double pa) {
    return describeModulus(pa);
}

/// "a", "a and b", "a, b and c".
std::string joinList(const std::vector<std::string>& items) {
    std::string text;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) text += i + 1 == items.size() ? " and " : ", ";
        text += items[i];
    }
    return text;
}

std::string dimensionValue(int dimension, const ParticleParameters& p) {
    switch (dimension) {
        case kFriction:
            return "φ_μ = " + format("%.1f°", p.frictionDeg);
        case kLogModulus:
            return "E_p = " + modulusText(p.youngModulusPa);
        case kPoisson:
            return "ν_p = " + format("%.3g", p.poissonRatio);
        default:
            return "μ_r = " + format("%.3g", p.rollingResistance);
    }
}

/// "φ_μ = 89.0° (upper end of bounds.friction_deg)" for each free parameter that sits on a
/// bound at the target's extreme and matters there: moving it to the middle of its range would
/// change the target by a quarter of its tolerance or more.
std::string boundsReached(const ExplanationInput& in, std::size_t target,
                          const ParticleParameters& p) {
    const SearchSpace& space = *in.space;
    const TargetSpec& t = in.targets[target];
    const double confining = in.request->targets.referenceConfiningPa;
    const TargetSurrogate& model = in.surrogate->target(target);
    const double here = model.predict(p, confining);
    std::string text;
    const std::vector<double> u = space.unit(p);
    for (std::size_t k = 0; k < space.size(); ++k) {
        const int d = space.free()[k];
        std::string side;
        if (u[k] <= kOnBound) side = "lower";
        if (u[k] >= 1.0 - kOnBound) side = "upper";
        if (side.empty()) continue;
        std::vector<double> moved = u;
        moved[k] = 0.5;
        const double there = model.predict(space.parameters(moved), confining);
        if (std::abs(normalisedError(t, here) - normalisedError(t, there)) < kMatters) continue;
        if (!text.empty()) text += ", ";
        text += dimensionValue(d, p) + " (" + side + " end of " + boundsName(d) + ")";
    }
    return text;
}

std::string runsAndTime(const CalibrationResult& r) {
    std::string text = plural(r.runsUsed, "new DEM run", "new DEM runs");
    if (r.small.runs > 0)
        text += " (" + std::to_string(r.small.runs) + " of them on the small sample, " +
                format("%.3g", r.studyRunEquivalents) + " study-sized runs' worth in all)";
    if (r.runsFromCache > 0)
        text += " (" + std::to_string(r.runsFromCache) + " more from the cache)";
    return text + " in " + format("%.3g s", r.wallSeconds);
}

std::string outcomeSentence(const TargetSpec& t, const TargetOutcome& o) {
    std::string name = describeTarget(t);
    name[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(name[0])));
    std::string text = name + (calibrated(t) ? "" : " (weight 0: reported, not calibrated)") +
                       ": target " + describeValue(t, o.target);
    if (o.verifiedRuns == 0) {
        return text + ", not verified by DEM (the surrogate predicts " +
               describeValue(t, o.predicted) + ").";
    }
    text += ", verified " + describeValue(t, o.verified);
    if (o.verifiedRuns >= 2) {
        const double scatter = isModulus(t.kind) ? o.scatter / o.verified : o.scatter;
        text += " ± " + describeDifference(t, scatter) + " over " + std::to_string(o.verifiedRuns) +
                " packings";
    } else {
        text += " on one packing";
    }
    text += " (error " + std::string(o.error >= 0.0 ? "+" : "") + describeDifference(t, o.error);
    text += o.withinTolerance ? ", within" : ", outside";
    text += " the " + describeDifference(t, t.tolerance) + " tolerance; the surrogate predicted " +
            describeValue(t, o.predicted) + ").";
    return text;
}

constexpr double kNotEstimated = std::numeric_limits<double>::quiet_NaN();

// For a friction or ψ below what the bounds give: the lower end of φ_μ, else of μ_r, that is
// not at zero yet (both fall with the grains' grip).
std::optional<BoundsRemedy> lowerGripRemedy(const SearchSpace& space) {
    using End = BoundsRemedy::End;
    if (space.lower(kFriction) > 0.0)
        return BoundsRemedy{boundsName(kFriction), End::Lower, kNotEstimated, kNotEstimated};
    if (space.lower(kRolling) > 0.0)
        return BoundsRemedy{boundsName(kRolling), End::Lower, kNotEstimated, kNotEstimated};
    return std::nullopt;
}

std::optional<BoundsRemedy> frictionRemedy(const ExplanationInput& in, std::size_t i,
                                           bool tooHigh) {
    const TargetSpec& t = in.targets[i];
    const TargetRange& range = in.ranges[i];
    const SearchSpace& space = *in.space;
    using End = BoundsRemedy::End;
    if (!tooHigh) return lowerGripRemedy(space);  // none: frictionless spheres, outside the model
    if (space.upper(kFriction) < maxFrictionDeg()) {
        ParticleParameters relaxed = range.argMax;
        relaxed.frictionDeg = maxFrictionDeg();
        const double reach =
            in.surrogate->target(i).predict(relaxed, in.request->targets.referenceConfiningPa);
        if (reach + t.tolerance >= t.value)
            return BoundsRemedy{boundsName(kFriction), End::Upper, maxFrictionDeg(), reach};
    }
    // Smooth spheres in plane strain saturate: only rolling resistance lifts friction further.
    return BoundsRemedy{boundsName(kRolling), End::Upper, kNotEstimated, kNotEstimated};
}

std::optional<BoundsRemedy> modulusRemedy(const ExplanationInput& in, std::size_t i, bool tooHigh) {
    const TargetSpec& t = in.targets[i];
    const TargetRange& range = in.ranges[i];
    const double m = in.surrogate->target(i).stressExponent();
    const double extreme = tooHigh ? range.max : range.min;
    const ParticleParameters& at = tooHigh ? range.argMax : range.argMin;
    if (!(m < 1.0)) return std::nullopt;
    // E ∝ E_p^(1−m) at fixed φ_μ: the E_p that scales the extreme onto the target.
    const double needed = at.youngModulusPa * std::pow(t.value / extreme, 1.0 / (1.0 - m));
    return BoundsRemedy{boundsName(kLogModulus),
                        tooHigh ? BoundsRemedy::End::Upper : BoundsRemedy::End::Lower, needed,
                        kNotEstimated};
}

// m = β0 + … + β2 ln(σ_c/E_p) on its surrogate: the E_p that moves the extreme onto the target,
// when the trend has a slope that way and it lies within a factor of ten beyond the bound (m's
// trend is a drift, not a law: further out the model does not know).
std::optional<BoundsRemedy> stressExponentRemedy(const ExplanationInput& in, std::size_t i,
                                                 bool tooHigh) {
    const TargetSpec& t = in.targets[i];
    const TargetRange& range = in.ranges[i];
    const double slope = in.surrogate->target(i).stressExponent();
    const double extreme = tooHigh ? range.max : range.min;
    const ParticleParameters& at = tooHigh ? range.argMax : range.argMin;
    if (!(std::abs(slope) > 1e-3) || !in.space->isFree(kLogModulus)) return std::nullopt;
    // ΔL = Δm / β2, and L = ln(σ_c/E_p): E_p falls as L rises.
    const double needed = at.youngModulusPa * std::exp(-(t.value - extreme) / slope);
    const double(&bounds)[2] = in.request->bounds.youngModulusPa;
    const double bound = needed < at.youngModulusPa ? bounds[0] : bounds[1];
    if (!(needed > bound / 10.0 && needed < bound * 10.0)) return std::nullopt;
    return BoundsRemedy{
        boundsName(kLogModulus),
        needed < at.youngModulusPa ? BoundsRemedy::End::Lower : BoundsRemedy::End::Upper, needed,
        kNotEstimated};
}

// Rolling resistance up to which ψ's remedy asks the model: the README's example opens it to 0.3,
// where μ_r/(μ_r + 0.1) of the trend is 3/4 of the way to its ceiling.
constexpr double kRollingReach = 0.3;

// ψ rises with φ_μ and, in DEM, with rolling resistance: the first bound whose relaxing the
// model says moves the extreme onto the target (its prior gives μ_r no sign, so only runs with
// rolling resistance can say so); for a ψ below the range, a lower bound that is not at zero.
// None: no particle parameter within reach gets there, and the sentence names the sample.
std::optional<BoundsRemedy> dilatancyRemedy(const ExplanationInput& in, std::size_t i,
                                            bool tooHigh) {
    const TargetSpec& t = in.targets[i];
    const TargetRange& range = in.ranges[i];
    const SearchSpace& space = *in.space;
    using End = BoundsRemedy::End;
    if (!tooHigh) return lowerGripRemedy(space);
    const TargetSurrogate& model = in.surrogate->target(i);
    const double confining = in.request->targets.referenceConfiningPa;
    const auto reaches = [&](double reach) { return reach + t.tolerance >= t.value; };
    if (space.upper(kFriction) < maxFrictionDeg()) {
        ParticleParameters relaxed = range.argMax;
        relaxed.frictionDeg = maxFrictionDeg();
        const double reach = model.predict(relaxed, confining);
        if (reaches(reach))
            return BoundsRemedy{boundsName(kFriction), End::Upper, maxFrictionDeg(), reach};
    }
    if (space.upper(kRolling) < kRollingReach) {
        ParticleParameters relaxed = range.argMax;
        relaxed.rollingResistance = kRollingReach;
        const double reach = model.predict(relaxed, confining);
        if (reaches(reach))
            return BoundsRemedy{boundsName(kRolling), End::Upper, kRollingReach, reach};
    }
    return std::nullopt;
}

std::optional<BoundsRemedy> poissonRemedy(const ExplanationInput& in) {
    // ν barely depends on ν_p in the study, so neither bound is sure to reach it: widen one.
    const int dimension = in.space->isFree(kPoisson) ? kFriction : kPoisson;
    return BoundsRemedy{boundsName(dimension), BoundsRemedy::End::Either, kNotEstimated,
                        kNotEstimated};
}

std::string frictionRemedySentence(const ExplanationInput& in, std::size_t i,
                                   const std::optional<BoundsRemedy>& remedy) {
    const TargetSpec& t = in.targets[i];
    const SearchSpace& space = *in.space;
    if (!remedy) {
        return " Even frictionless spheres give about " + describeValue(t, in.ranges[i].min) +
               " here: a lower friction is outside this model.";
    }
    const bool rolling = remedy->field == boundsName(kRolling);
    const int dimension = rolling ? kRolling : kFriction;
    if (remedy->end == BoundsRemedy::End::Lower) {
        return " Lowering the lower end of " + remedy->field + " (now " +
               format(rolling ? "%.3g" : "%.3g°", space.lower(dimension)) + ") would lower it.";
    }
    if (!rolling) {
        return " Raising the upper end of bounds.friction_deg to " +
               format("%.3g°", remedy->value) + " would reach it (the surrogate predicts " +
               describeValue(t, remedy->predicted) + ").";
    }
    if (space.upper(kRolling) <= 0.0) {
        return " Allow rolling resistance (bounds.rolling_resistance), which the study names as "
               "the fix for friction above ~" +
               format("%.0f°", kSmoothSphereCeilingDeg) +
               ": smooth spheres in plane strain saturate, and no other parameter in the bounds "
               "lifts it.";
    }
    return " Raising the upper end of bounds.rolling_resistance (now " +
           format("%.3g", space.upper(kRolling)) + ") would lift it further.";
}

std::string modulusRemedySentence(const ExplanationInput& in, std::size_t i,
                                  const std::optional<BoundsRemedy>& remedy) {
    if (!remedy) return "";
    return " The soil's modulus scales like E_p^(1−m) with m = " +
           format("%.2f", in.surrogate->target(i).stressExponent()) + ": widening " +
           remedy->field + " to about " + modulusText(remedy->value) + " would reach it.";
}

std::string poissonRemedySentence(const std::optional<BoundsRemedy>& remedy) {
    std::string text =
        " In the study ν fell with φ_μ and σ_c (0.12–0.68 over its tests) and barely depended on "
        "ν_p;";
    if (remedy && remedy->field == boundsName(kPoisson)) {
        text +=
            " freeing the particle's Poisson's ratio (bounds.poisson) or widening "
            "bounds.friction_deg may widen the range, or the target may be outside what "
            "spheres give.";
    } else {
        text +=
            " widening bounds.friction_deg may widen the range, or the target may be outside "
            "what spheres give.";
    }
    return text;
}

std::string stressExponentRemedySentence(const std::optional<BoundsRemedy>& remedy) {
    std::string text =
        " Hertz-Mindlin contacts give m = 1/3 where they stay elastic; sliding and the rebuilding "
        "of the contact network add to it, and the model's m is what these bounds give.";
    if (remedy) {
        return text + " Moving bounds.E_MPa's " + std::string(toString(remedy->end)) +
               " end to about " + describeModulus(remedy->value) +
               " would reach it, by the model's trend of m with σ_c/E_p (an extrapolation).";
    }
    return text +
           " No particle parameter within reach moves it that far: another contact law (a "
           "stiffness that grows faster with the contact force) or another fabric (a looser "
           "sample.relative_density may raise m) would.";
}

std::string dilatancyRemedySentence(const ExplanationInput& in, std::size_t i, bool tooHigh,
                                    const std::optional<BoundsRemedy>& remedy) {
    const TargetSpec& t = in.targets[i];
    const SearchSpace& space = *in.space;
    if (!tooHigh) {
        if (!remedy)
            return " Frictionless smooth grains already give this much here: a looser sample "
                   "(a lower sample.relative_density) dilates less.";
        const bool rolling = remedy->field == boundsName(kRolling);
        return " Lowering the lower end of " + remedy->field + " (now " +
               format(rolling ? "%.3g" : "%.3g°", space.lower(rolling ? kRolling : kFriction)) +
               ") would lower it.";
    }
    if (!remedy) {
        std::string text =
            " No particle parameter within reach lifts it that far by the model's trend.";
        if (space.upper(kRolling) <= 0.0)
            text +=
                " Rolling resistance (bounds.rolling_resistance) lifts the peak friction in DEM "
                "and may lift ψ with it, but no run here had any.";
        return text +
               " A denser sample (a higher sample.relative_density) dilates more, as a denser "
               "sand does (Bolton: ψ ≈ (φ_peak − φ_cv)/0.8 grows with the density index).";
    }
    if (remedy->field == boundsName(kFriction))
        return " Raising the upper end of bounds.friction_deg to " +
               format("%.3g°", remedy->value) + " would reach it (the surrogate predicts " +
               describeValue(t, remedy->predicted) + ").";
    return " Raising the upper end of bounds.rolling_resistance to " +
           format("%.3g", remedy->value) + " would reach it (the surrogate predicts " +
           describeValue(t, remedy->predicted) + ", by its trend of ψ with μ_r).";
}

// E_oed^ref scales with E_p as E50 does: what a request for both can miss is their ratio, which
// the model states (at `at`, where it gives E_oed^ref `oedometer`) only where it differs from the
// targets' by more than the tolerance.
std::string oedometerRatioSentence(const ExplanationInput& in, std::size_t i,
                                   const ParticleParameters& at, double oedometer) {
    const TargetSpec& t = in.targets[i];
    const auto e50 = std::find_if(in.targets.begin(), in.targets.end(), [](const TargetSpec& s) {
        return s.kind == TargetKind::Modulus && s.modulus == ModulusDefinition::Secant50 &&
               calibrated(s);
    });
    if (e50 == in.targets.end() || !in.surrogate) return "";
    const double modelE50 = in.surrogate->target(static_cast<std::size_t>(e50 - in.targets.begin()))
                                .predict(at, in.request->targets.referenceConfiningPa);
    const double ratio = oedometer / modelE50;
    const double asked = t.value / e50->value;
    if (!(ratio > 0.0) || !(std::abs(std::log(ratio / asked)) > std::log1p(t.tolerance))) return "";
    return " At " + describeParameters(at) + " the model's E_oed^ref/E50 is " +
           format("%.2f", ratio) + ", the targets' " + format("%.2f", asked) +
           ": E_p moves both alike (as E_p^(1−m)), so their ratio is the contact law's and the "
           "fabric's; another sample.relative_density, or a contact law with another ratio of "
           "tangential to normal stiffness, would move it.";
}

std::string oedometerRemedySentence(const ExplanationInput& in, std::size_t i, bool tooHigh,
                                    const std::optional<BoundsRemedy>& remedy) {
    const TargetRange& range = in.ranges[i];
    return modulusRemedySentence(in, i, remedy) +
           oedometerRatioSentence(in, i, tooHigh ? range.argMax : range.argMin,
                                  tooHigh ? range.max : range.min);
}

std::string unreachableSentence(const ExplanationInput& in, std::size_t i) {
    const TargetSpec& t = in.targets[i];
    const TargetRange& range = in.ranges[i];
    const bool tooHigh = t.value > range.max;
    const std::optional<BoundsRemedy>& remedy = in.result->targets[i].remedy;
    std::string text = describeTarget(t) + " " + describeValue(t, t.value) +
                       " is out of reach within the bounds: the model spans " +
                       describeValue(t, range.min) + " to " + describeValue(t, range.max);
    text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    const std::string where = boundsReached(in, i, tooHigh ? range.argMax : range.argMin);
    text += where.empty() ? "." : (tooHigh ? ", highest at " : ", lowest at ") + where + ".";
    switch (t.kind) {
        case TargetKind::PeakFriction:
        case TargetKind::ResidualFriction:
            return text + frictionRemedySentence(in, i, remedy);
        case TargetKind::Modulus:
            return text + modulusRemedySentence(in, i, remedy);
        case TargetKind::Poisson:
            return text + poissonRemedySentence(remedy);
        case TargetKind::Dilatancy:
            return text + dilatancyRemedySentence(in, i, tooHigh, remedy);
        case TargetKind::StressExponent:
            return text + stressExponentRemedySentence(remedy);
        case TargetKind::OedometerModulus:
            return text + oedometerRemedySentence(in, i, tooHigh, remedy);
    }
    return text;
}

/// With a target out of reach: what the answer gave up and what it kept.
std::string tradeOffSentence(const ExplanationInput& in) {
    const CalibrationResult& result = *in.result;
    std::vector<std::string> unreachable;
    std::vector<std::string> met;
    std::vector<std::string> missed;
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        const TargetOutcome& o = result.targets[i];
        if (!calibrated(in.targets[i])) continue;
        std::vector<std::string>& list =
            !o.reachable ? unreachable : (o.withinTolerance ? met : missed);
        list.push_back(describeTarget(in.targets[i]));
    }
    std::string text = "The answer takes " + joinList(unreachable) +
                       (unreachable.size() == 1 ? " as close to its target" : " as close") +
                       " as the bounds allow";
    if (!met.empty()) text += " and still meets " + joinList(met) + " within tolerance";
    if (!missed.empty()) {
        text += (met.empty() ? "; " : ", while ") + joinList(missed) +
                (missed.size() == 1 ? " pays" : " pay") +
                " for it: the weighted error trades the targets against each other (raise a "
                "weight to favour its target)";
    }
    return text + ".";
}

/// Whether a target's value at `p` moves by kMatters tolerances or more when free dimension
/// `k` moves by a tenth of its range: the dimensions a target pins down.
bool sensitive(const ExplanationInput& in, std::size_t target, std::size_t k,
               const ParticleParameters& p) {
    const SearchSpace& space = *in.space;
    const TargetSpec& t = in.targets[target];
    const double confining = in.request->targets.referenceConfiningPa;
    const TargetSurrogate& model = in.surrogate->target(target);
    std::vector<double> low = space.unit(p);
    std::vector<double> high = low;
    low[k] = std::max(0.0, low[k] - 0.05);
    high[k] = std::min(1.0, high[k] + 0.05);
    const double change = normalisedError(t, model.predict(space.parameters(high), confining)) -
                          normalisedError(t, model.predict(space.parameters(low), confining));
    return std::abs(change) >= kMatters;
}

/// With targets given up for the others: which were kept and which relaxed ("" if none).
std::string relaxedSentence(const ExplanationInput& in) {
    std::vector<std::string> kept;
    std::vector<std::string> relaxed;
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        if (!calibrated(in.targets[i])) continue;
        (in.result->targets[i].relaxed ? relaxed : kept).push_back(describeTarget(in.targets[i]));
    }
    if (relaxed.empty() || kept.empty()) return "";
    return std::string("The search kept ") + joinList(kept) + " and gave up " + joinList(relaxed) +
           ", taken only as close as the kept targets allow (the least weight gives way first; at "
           "equal "
           "weights Poisson's ratio, then E, then residual friction before peak friction)";
}

/// Whether target `target` can still be met with dimension `dimension` held at `p`'s value:
/// then that target does not really pin the dimension (another parameter makes up for it, as
/// E_p does for a modulus when φ_μ is set by friction).
bool adaptsWithout(const ExplanationInput& in, std::size_t target, int dimension,
                   const ParticleParameters& p) {
    ParameterBounds bounds = in.request->bounds;
    switch (dimension) {
        case kFriction:
            bounds.frictionDeg[0] = bounds.frictionDeg[1] = p.frictionDeg;
            break;
        case kLogModulus:
            bounds.youngModulusPa[0] = bounds.youngModulusPa[1] = p.youngModulusPa;
            break;
        case kPoisson:
            bounds.poissonRatio[0] = bounds.poissonRatio[1] = p.poissonRatio;
            break;
        default:
            bounds.rollingResistance[0] = bounds.rollingResistance[1] = p.rollingResistance;
            break;
    }
    std::vector<double> weights(in.targets.size(), 0.0);
    weights[target] = 1.0;
    const SurrogateAnswer answer =
        searchAnswer(*in.surrogate, in.targets, weights, SearchSpace(bounds),
                     in.request->targets.referenceConfiningPa, {});
    return std::abs(normalisedError(in.targets[target], answer.predicted[target])) <= 1.0;
}

std::string conflictSentence(const ExplanationInput& in) {
    const std::optional<ConflictAccount>& account = in.result->conflict;
    if (!account) return "";
    if (!account->parameter) {
        std::vector<std::string> relaxed;
        std::vector<std::string> parameters;
        for (std::size_t i = 0; i < in.targets.size(); ++i) {
            if (calibrated(in.targets[i]) && in.result->targets[i].relaxed)
                relaxed.push_back(describeTarget(in.targets[i]));
        }
        static const char* const kNames[] = {"φ_μ", "E_p", "ν_p", "μ_r"};
        for (const int d : in.space->free())
            parameters.push_back(kNames[d]);
        if (relaxed.empty() || parameters.empty())
            return "The answer is the compromise that minimises the weighted error.";
        // No one parameter that the targets disagree on: the conflict is in how they share
        // all of them.
        return std::string(
                   "No single parameter separates them: the kept targets take up the "
                   "freedom of ") +
               joinList(parameters) + " that " + joinList(relaxed) +
               " would need; give a relaxed target more weight than the others to keep it "
               "instead.";
    }
    const int dimension = static_cast<int>(*account->parameter);  // Dimension's order
    std::string text = "They pull apart: ";
    bool first = true;
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        const TargetOutcome& o = in.result->targets[i];
        if (!o.alone || std::find(account->targets.begin(), account->targets.end(), o.name) ==
                            account->targets.end())
            continue;
        if (!first) text += ", ";
        first = false;
        text += describeTarget(in.targets[i]) + " alone would need " +
                dimensionValue(dimension, *o.alone);
    }
    std::vector<std::string> weights;
    for (const TargetSpec& t : in.targets) {
        if (calibrated(t)) weights.push_back(describeTarget(t) + " " + format("%.3g", t.weight));
    }
    if (!relaxedSentence(in).empty()) {
        return text + std::string(" (weights: ") + joinList(weights) +
               "); give a relaxed target more weight than the others to keep it instead.";
    }
    text += "; the answer is the compromise that minimises the weighted error (weights: " +
            joinList(weights) + "); raise a target's weight to favour it.";
    return text;
}

std::string unmeasuredSentence(const ExplanationInput& in) {
    const UnmeasuredDefinition& u = *in.unmeasured;
    const TargetSpec& t = in.targets[u.target];
    std::string text = "Unmeasurable on this sample: " + describeTarget(t) + " gave no value on " +
                       std::to_string(u.missing) + " of the " + plural(u.runs, "run", "runs") +
                       " so far (the run's report says why: e.g. a dense sample still "
                       "dilating in its unload-reload loop, a curve without a peak), so the "
                       "calibration stopped instead of spending its budget";
    std::vector<std::string> measurable;
    for (const auto& a : u.alternatives) {
        if (a.measured * 2 <= u.runs) continue;
        measurable.push_back(a.name + " (" + a.request + ", a value on " +
                             std::to_string(a.measured) + " of them)");
    }
    if (!measurable.empty()) {
        text += "; the same runs measured " + joinList(measurable) + ": ask for one of those";
    } else {
        text +=
            "; no other definition of it was measured on most of them either: a looser "
            "sample (lower relative_density) or another test may be measurable";
    }
    return text + " (" + runsAndTime(*in.result) + ").";
}

std::string stopSentence(const ExplanationInput& in) {
    const CalibrationRequest& r = *in.request;
    switch (in.result->stop) {
        case StopReason::RunBudget:
            return "the budget of " + plural(r.budget.maxRuns, "new DEM run", "new DEM runs") +
                   " was spent";
        case StopReason::TimeBudget:
            return "the time budget of " + format("%.3g s", r.budget.maxSeconds) + " was spent";
        case StopReason::Settled:
            return "the answer stopped moving (the next one would change no target by more than a "
                   "quarter of its tolerance from a point already verified)";
        case StopReason::IterationLimit:
            return "the iteration limit was reached";
        case StopReason::LaboratoryFailed:
            return "the laboratory could not run the answer (" + in.laboratoryFailure + ")";
        case StopReason::DefinitionNotMeasured:
        case StopReason::Converged:
        case StopReason::Cancelled:
            break;
    }
    return "";
}

}  // namespace

std::string format(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

std::string plural(int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string describeParameters(const ParticleParameters& p) {
    return dimensionValue(kFriction, p) + ", " + dimensionValue(kLogModulus, p) + ", " +
           dimensionValue(kPoisson, p) + ", " + dimensionValue(kRolling, p);
}

std::optional<BoundsRemedy> remedyFor(const ExplanationInput& in, std::size_t i) {
    const bool tooHigh = in.targets[i].value > in.ranges[i].max;
    switch (in.targets[i].kind) {
        case TargetKind::PeakFriction:
        case TargetKind::ResidualFriction:
            return frictionRemedy(in, i, tooHigh);
        case TargetKind::Modulus:
            return modulusRemedy(in, i, tooHigh);
        case TargetKind::Poisson:
            return poissonRemedy(in);
        case TargetKind::Dilatancy:
            return dilatancyRemedy(in, i, tooHigh);
        case TargetKind::StressExponent:
            return stressExponentRemedy(in, i, tooHigh);
        case TargetKind::OedometerModulus:
            return modulusRemedy(in, i, tooHigh);
    }
    return std::nullopt;
}

ConflictAccount conflictAccount(const ExplanationInput& in) {
    const SearchSpace& space = *in.space;
    ConflictAccount account;
    // The parameter that the targets pinning it down disagree on most.
    double widest = 0.0;
    for (std::size_t k = 0; k < space.size(); ++k) {
        std::vector<std::size_t> pinning;
        double low = 1e300;
        double high = -1e300;
        for (std::size_t i = 0; i < in.alone.size(); ++i) {
            if (!calibrated(in.targets[i]) || !sensitive(in, i, k, in.alone[i].parameters))
                continue;
            // Pinned only if the target cannot be met at another target's choice of it.
            bool adapts = true;
            for (std::size_t j = 0; j < in.alone.size() && adapts; ++j) {
                if (j != i && calibrated(in.targets[j]))
                    adapts = adaptsWithout(in, i, space.free()[k], in.alone[j].parameters);
            }
            if (adapts) continue;
            pinning.push_back(i);
            const double u = space.unit(in.alone[i].parameters)[k];
            low = std::min(low, u);
            high = std::max(high, u);
        }
        if (pinning.size() >= 2 && high - low > widest) {
            widest = high - low;
            account.parameter = static_cast<Parameter>(space.free()[k]);  // the same order
            account.targets.clear();
            for (const std::size_t i : pinning)
                account.targets.push_back(in.targets[i].name);
        }
    }
    return account;
}

std::string explainCalibration(const ExplanationInput& in) {
    const CalibrationResult& result = *in.result;
    const bool verified = !result.verification.empty();
    const std::string answer = describeParameters(result.parameters);
    std::string text;
    switch (result.status) {
        case CalibrationStatus::Converged:
            text = "Converged: " + answer +
                   " reproduce every target within tolerance on the mean of " +
                   plural(static_cast<int>(result.verification.size()), "packing", "packings") +
                   ", settled by the model of every run (each target within tolerance with "
                   "a probability of at least " +
                   format("%.0f %%", 100.0 * result.verdictLevel) + " jointly) (" +
                   runsAndTime(result) + ", " +
                   (result.iterations == 0
                        ? "verified earlier: the laboratory already held these runs"
                        : plural(result.iterations, "verification", "verifications")) +
                   ").";
            break;
        case CalibrationStatus::Unsettled:
            text = "Unsettled: " + answer + " may meet every target, but " + unsettledSentence(in) +
                   " (" + runsAndTime(result) + ").";
            break;
        case CalibrationStatus::Infeasible:
            if (const std::string relaxed = relaxedSentence(in); !relaxed.empty()) {
                text = "The targets cannot all be met together within the bounds. " + relaxed +
                       ": " + answer + " (" + runsAndTime(result) + ").";
                break;
            }
            text = (in.conflict ? "The targets cannot all be met together within the bounds; "
                                  "the best compromise is "
                                : "Not every target can be reached within the bounds; the "
                                  "nearest reachable answer is ") +
                   answer + " (" + runsAndTime(result) + ").";
            break;
        case CalibrationStatus::BudgetExhausted:
            text = "Stopped before every target was met: " + stopSentence(in) + ". " +
                   (verified ? "The best verified answer is "
                             : "The surrogate's answer, not "
                               "verified, is ") +
                   answer + " (" + runsAndTime(result) + ").";
            break;
        case CalibrationStatus::Unmeasurable:
            text = in.unmeasured ? unmeasuredSentence(in) : "Unmeasurable.";
            break;
        case CalibrationStatus::Cancelled:
            text = std::string("Cancelled. ") +
                   (verified ? "The best verified answer so far is "
                             : "No answer was verified; the surrogate's is ") +
                   answer + " (" + runsAndTime(result) + ").";
            break;
    }
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        text += ' ';
        text += outcomeSentence(in.targets[i], result.targets[i]);
    }
    if (result.status == CalibrationStatus::Infeasible && !result.evidence.empty()) {
        text += ' ';
        text += evidenceSentence(in);
    }
    text += ' ';
    text += intervalsSentence(in);
    bool anyUnreachable = false;
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        if (result.targets[i].reachable || !calibrated(in.targets[i])) continue;
        anyUnreachable = true;
        text += ' ';
        text += unreachableSentence(in, i);
    }
    // Appended piecewise: `" " + f()` trips a GCC 12 -Wrestrict false positive when inlined.
    if (anyUnreachable && in.targets.size() > 1) {
        text += ' ';
        text += tradeOffSentence(in);
    }
    if (in.conflict && result.conflict) {
        text += ' ';
        text += conflictSentence(in);
    }
    // An E_oed^ref given up beside E50^ref: the ratio the answer's model gives.
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        if (in.targets[i].kind != TargetKind::OedometerModulus || !result.targets[i].relaxed ||
            !in.surrogate)
            continue;
        const double there = in.surrogate->target(i).predict(
            result.parameters, in.request->targets.referenceConfiningPa);
        text += oedometerRatioSentence(in, i, result.parameters, there);
    }
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
        if (in.targets[i].kind != TargetKind::Modulus) continue;
        const TargetSurrogate& model = in.surrogate->target(i);
        text +=
            " The surrogate's stiffness law is E ∝ E_p^(1−m) σ_c^m with m = " +
            format("%.2f", model.stressExponent()) +
            (model.stressRatioSpread()
                 ? ", fitted to " + plural(static_cast<int>(model.pointCount()), "run", "runs") +
                       " spanning E_p = " + modulusText(model.modulusRangePa()[0]) + " to " +
                       modulusText(model.modulusRangePa()[1]) + "."
                 : (model.pointCount() == 0 ? " (the Hertzian prior: no usable runs)."
                                            : " (the Hertzian prior: the runs had one σ_c/E_p)."));
    }
    return text;
}

}  // namespace graincal::calibration::detail

#include "intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "statistics.hpp"
#include "verification.hpp"

namespace graincal::calibration::detail {

namespace {

constexpr int kGridPoints[] = {1, 801, 121, 31, 13};
constexpr int kBisections = 30;
// The steps the normalised sensitivities are per: 1° of φ_μ, 10 % of E_p (in ln E_p), 0.01 of
// ν_p and of μ_r.
constexpr double kSteps[kDimensionCount] = {1.0, 0.0953101798043249, 0.01, 0.01};

Parameter parameterOf(int dimension) {
    switch (dimension) {
        case kFriction:
            return Parameter::Friction;
        case kLogModulus:
            return Parameter::Modulus;
        case kPoisson:
            return Parameter::Poisson;
        default:
            return Parameter::Rolling;
    }
}

double parameterValue(int dimension, const ParticleParameters& p) {
    switch (dimension) {
        case kFriction:
            return p.frictionDeg;
        case kLogModulus:
            return p.youngModulusPa;
        case kPoisson:
            return p.poissonRatio;
        default:
            return p.rollingResistance;
    }
}

int includedCount(const UncertaintyInput& in) {
    return static_cast<int>(std::count(in.include.begin(), in.include.end(), true));
}

/// The one-sided level per target: Bonferroni over the targets the region answers for.
double zFor(const UncertaintyInput& in) {
    const int count = std::max(1, includedCount(in));
    return 1.0 - (1.0 - in.level) / count;
}

/// The `level` quantile of the model's Student t (its degrees of freedom are the same
/// everywhere for one model: the runs plus the scale's prior).
double quantileOf(double level, double degrees) {
    thread_local double lastLevel = -1.0;
    thread_local double lastDegrees = -1.0;
    thread_local double last = 0.0;
    if (level != lastLevel || degrees != lastDegrees) {
        last = studentQuantile(level, degrees);
        lastLevel = level;
        lastDegrees = degrees;
    }
    return last;
}

bool plausibleWith(const UncertaintyInput& in, double level, const ParticleParameters& p) {
    for (std::size_t t = 0; t < in.targets.size(); ++t) {
        if (!in.include[t]) continue;
        const TargetSurrogate& model = in.surrogate->target(t);
        const auto [low, high] = toleranceBand(in.targets[t], p);
        const KrigingPrediction post = model.posterior(p, in.confiningPa);
        if (post.mean >= low && post.mean <= high) continue;
        const double spread = quantileOf(level, post.degreesOfFreedom) * std::sqrt(post.variance);
        if (post.mean < low - spread || post.mean > high + spread) return false;
    }
    return true;
}

/// Π_t P(expected response within tolerance) under the posterior.
double probability(const UncertaintyInput& in, const ParticleParameters& p) {
    double product = 1.0;
    for (std::size_t t = 0; t < in.targets.size(); ++t) {
        if (!in.include[t]) continue;
        const KrigingPrediction post = in.surrogate->target(t).posterior(p, in.confiningPa);
        const auto [low, high] = toleranceBand(in.targets[t], p);
        const double s = std::sqrt(post.variance);
        if (s <= 0.0) {
            product *= post.mean >= low && post.mean <= high ? 1.0 : 0.0;
        } else {
            product *= studentCdf((high - post.mean) / s, post.degreesOfFreedom) -
                       studentCdf((low - post.mean) / s, post.degreesOfFreedom);
        }
    }
    return product;
}

double meanError(const UncertaintyInput& in, const ParticleParameters& p) {
    double sum = 0.0;
    for (std::size_t t = 0; t < in.targets.size(); ++t) {
        if (!in.include[t]) continue;
        const double e =
            normalisedError(in.targets[t], in.surrogate->target(t).predict(p, in.confiningPa));
        sum += e * e;
    }
    return sum;
}

std::vector<Sensitivity> sensitivities(const UncertaintyInput& in) {
    std::vector<Sensitivity> out;
    const SearchSpace& space = *in.space;
    const Coordinates at = toCoordinates(in.answer);
    for (std::size_t t = 0; t < in.targets.size(); ++t) {
        const TargetSpec& spec = in.targets[t];
        const TargetSurrogate& model = in.surrogate->target(t);
        for (const int d : space.free()) {
            Coordinates low = at;
            Coordinates high = at;
            low[d] -= 0.5 * kSteps[d];
            high[d] += 0.5 * kSteps[d];
            // φ_μ and μ_r stay physical: a one-sided difference at zero.
            if ((d == kFriction || d == kRolling) && low[d] < 0.0) {
                low[d] = 0.0;
                high[d] = kSteps[d];
            }
            const ParticleParameters pl = toParameters(low);
            const ParticleParameters ph = toParameters(high);
            const double vl = model.predict(pl, in.confiningPa);
            const double vh = model.predict(ph, in.confiningPa);
            Sensitivity s;
            s.target = spec.name;
            s.parameter = parameterOf(d);
            s.derivative = (vh - vl) / (parameterValue(d, ph) - parameterValue(d, pl));
            s.tolerancesPerStep = (normalisedError(spec, vh) - normalisedError(spec, vl)) *
                                  kSteps[d] / (high[d] - low[d]);
            out.push_back(s);
        }
    }
    return out;
}

/// Targets not among these that respond to a parameter where peak friction and E50 go flat.
std::vector<std::string> pinningTargets(const UncertaintyInput& in, Parameter parameter) {
    auto has = [&](TargetKind kind) {
        for (std::size_t t = 0; t < in.targets.size(); ++t) {
            if (in.include[t] && in.targets[t].kind == kind) return true;
        }
        return false;
    };
    std::vector<std::string> out;
    switch (parameter) {
        case Parameter::Friction:
            // Residual friction and dilatancy keep rising with φ_μ where the peak saturates; E50
            // at a second stress separates φ_μ's effect from E_p's.
            if (!has(TargetKind::ResidualFriction)) out.push_back("residual friction");
            if (!has(TargetKind::Dilatancy)) out.push_back("dilatancy");
            if (!has(TargetKind::StressExponent)) out.push_back("E50 at a second confining stress");
            break;
        case Parameter::Modulus:
            if (!has(TargetKind::StressExponent)) out.push_back("E50 at a second confining stress");
            if (!has(TargetKind::Modulus)) out.insert(out.begin(), "E50");
            break;
        case Parameter::Poisson:
            if (!has(TargetKind::Poisson)) out.push_back("Poisson's ratio (ν_ur)");
            out.push_back("E_ur");
            break;
        case Parameter::Rolling:
            if (!has(TargetKind::ResidualFriction)) out.push_back("residual friction");
            if (!has(TargetKind::Dilatancy)) out.push_back("dilatancy");
            break;
    }
    return out;
}

}  // namespace

bool plausible(const UncertaintyInput& in, const ParticleParameters& parameters) {
    return plausibleWith(in, zFor(in), parameters);
}

CalibrationUncertainty computeUncertainty(const UncertaintyInput& in) {
    CalibrationUncertainty out;
    out.level = in.level;
    for (std::size_t t = 0; t < in.targets.size(); ++t) {
        if (in.include[t]) out.targets.push_back(in.targets[t].name);
    }
    const SearchSpace& space = *in.space;
    const double z = zFor(in);  // the per-target level
    const std::size_t d = space.size();
    const int n = kGridPoints[std::min<std::size_t>(d, 4)];

    // The grid: the outermost plausible point along each free dimension, and the most probable.
    std::vector<double> lowest(d, std::numeric_limits<double>::infinity());
    std::vector<double> highest(d, -std::numeric_limits<double>::infinity());
    std::vector<std::vector<double>> lowestAt(d);
    std::vector<std::vector<double>> highestAt(d);
    double bestProbability = -1.0;
    double bestError = std::numeric_limits<double>::infinity();
    std::vector<double> bestUnit;
    bool found = false;
    std::vector<int> index(d, 0);
    std::vector<double> u(d);
    std::size_t extra = 0;
    for (bool more = true; more;) {
        bool fromGrid = extra == 0;
        if (fromGrid) {
            for (std::size_t k = 0; k < d; ++k)
                u[k] = n > 1 ? double(index[k]) / (n - 1) : 0.5;
        } else {
            u = space.unit(in.extra[extra - 1]);
            for (double& x : u)
                x = std::clamp(x, 0.0, 1.0);
        }
        const ParticleParameters p = space.parameters(u);
        if (plausibleWith(in, z, p)) {
            for (std::size_t k = 0; k < d; ++k) {
                if (u[k] < lowest[k]) {
                    lowest[k] = u[k];
                    lowestAt[k] = u;
                }
                if (u[k] > highest[k]) {
                    highest[k] = u[k];
                    highestAt[k] = u;
                }
            }
            const double prob = probability(in, p);
            const double error = meanError(in, p);
            if (prob > bestProbability + 1e-12 ||
                (std::abs(prob - bestProbability) <= 1e-12 && error < bestError)) {
                bestProbability = prob;
                bestError = error;
                bestUnit = u;
                found = true;
            }
        }
        more = false;
        if (fromGrid) {
            for (std::size_t k = 0; k < d; ++k) {
                if (++index[k] < n) {
                    more = true;
                    break;
                }
                index[k] = 0;
            }
        }
        // Then the extra points, one by one.
        if (!more && extra < in.extra.size()) {
            ++extra;
            more = true;
        }
    }
    out.regionEmpty = !found;

    // Refine each end between its outermost plausible grid point and the next one out.
    auto refine = [&](std::size_t k, const std::vector<double>& inside, double outward) {
        std::vector<double> a = inside;
        std::vector<double> b = inside;
        b[k] = std::clamp(inside[k] + outward / (n - 1), 0.0, 1.0);
        if (b[k] == a[k] || plausibleWith(in, z, space.parameters(b))) return b[k];
        for (int i = 0; i < kBisections; ++i) {
            std::vector<double> m = a;
            m[k] = 0.5 * (a[k] + b[k]);
            (plausibleWith(in, z, space.parameters(m)) ? a : b) = m;
        }
        return a[k];
    };

    for (int dimension = 0; dimension < kDimensionCount; ++dimension) {
        ParameterInterval interval;
        interval.parameter = parameterOf(dimension);
        interval.free = space.isFree(dimension);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        if (!interval.free) {
            const double value =
                parameterValue(dimension, space.parameters(std::vector<double>(d, 0.5)));
            interval.lower = out.regionEmpty ? nan : value;
            interval.upper = out.regionEmpty ? nan : value;
            out.intervals.push_back(interval);
            continue;
        }
        const auto k = static_cast<std::size_t>(
            std::find(space.free().begin(), space.free().end(), dimension) - space.free().begin());
        if (out.regionEmpty) {
            interval.lower = interval.upper = nan;
        } else {
            const double low = refine(k, lowestAt[k], -1.0);
            const double high = refine(k, highestAt[k], 1.0);
            std::vector<double> at = lowestAt[k];
            at[k] = low;
            interval.lower = parameterValue(dimension, space.parameters(at));
            at = highestAt[k];
            at[k] = high;
            interval.upper = parameterValue(dimension, space.parameters(at));
            interval.atLowerBound = low <= 0.0;
            interval.atUpperBound = high >= 1.0;
        }
        out.intervals.push_back(interval);
    }
    if (!out.regionEmpty) {
        out.best = space.parameters(bestUnit);
        out.bestProbability = std::max(0.0, bestProbability);
    }
    for (ParameterInterval& interval : out.intervals) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const int dimension = static_cast<int>(interval.parameter);
        interval.mostProbable = out.regionEmpty ? nan : parameterValue(dimension, out.best);
        interval.width = out.regionEmpty ? nan : interval.upper - interval.lower;
        interval.ratio =
            out.regionEmpty || !(interval.lower > 0.0) ? nan : interval.upper / interval.lower;
        interval.identified = !interval.free || (!out.regionEmpty && !interval.atLowerBound &&
                                                 !interval.atUpperBound);
        if (!interval.identified) interval.wouldPin = pinningTargets(in, interval.parameter);
    }
    out.answerInside = plausibleWith(in, z, in.answer);
    out.sensitivities = sensitivities(in);
    for (ParameterInterval& interval : out.intervals) {
        if (!interval.free) continue;
        double strongest = 0.0;
        for (const Sensitivity& s : out.sensitivities) {
            if (s.parameter != interval.parameter) continue;
            const auto t = static_cast<std::size_t>(
                std::find_if(in.targets.begin(), in.targets.end(),
                             [&](const TargetSpec& spec) { return spec.name == s.target; }) -
                in.targets.begin());
            if (!calibrated(in.targets[t]) || std::abs(s.tolerancesPerStep) <= strongest) continue;
            strongest = std::abs(s.tolerancesPerStep);
            interval.pinnedBy = s.target;
        }
    }
    return out;
}

}  // namespace graincal::calibration::detail

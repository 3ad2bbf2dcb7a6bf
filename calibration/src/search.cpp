#include "search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>

namespace graincal::calibration::detail {

namespace {

// The surrogate costs microseconds, so these budgets are about determinism and the ~1e-4 of
// a unit range that matters, not about time.
constexpr int kGlobalEvaluationsBase = 200;
constexpr int kGlobalEvaluationsPerDimension = 250;
constexpr int kLocalEvaluationsPerDimension = 300;
// Tie-break: parameters no target pins down go to the centre of their bounds, rolling
// resistance to zero. Small against one tolerance (e² = 1) so they never trade accuracy.
constexpr double kCentrePenalty = 1e-4;
constexpr double kRollingPenalty = 1e-2;
// Errors beyond this many tolerances count linearly (Huber 1964): a target out of reach pulls
// on the others with a bounded force, so the answer meets them and takes the unreachable one
// as close as that allows, instead of trading every other target for a sliver of it.
constexpr double kLinearBeyond = 3.0;

double targetLoss(double e) {
    const double a = std::abs(e);
    return a <= kLinearBeyond ? e * e : 2.0 * kLinearBeyond * a - kLinearBeyond * kLinearBeyond;
}

struct Tracked {
    const std::function<double(std::span<const double>)>* f;
    BoxMinimum best;
};

double trampoline(unsigned n, const double* x, double* /*gradient*/, void* data) {
    auto* tracked = static_cast<Tracked*>(data);
    const std::span<const double> u(x, n);
    double value = (*tracked->f)(u);
    if (!std::isfinite(value)) value = std::numeric_limits<double>::max();
    if (value < tracked->best.value) {
        tracked->best.value = value;
        tracked->best.unit.assign(x, x + n);
    }
    return value;
}

void runOptimizer(nlopt::algorithm algorithm, std::size_t dimensions, Tracked& tracked,
                  std::vector<double> start, int maxEvaluations) {
    nlopt::opt opt(algorithm, static_cast<unsigned>(dimensions));
    opt.set_lower_bounds(std::vector<double>(dimensions, 0.0));
    opt.set_upper_bounds(std::vector<double>(dimensions, 1.0));
    opt.set_min_objective(trampoline, &tracked);
    opt.set_maxeval(maxEvaluations);
    opt.set_xtol_abs(1e-7);
    opt.set_ftol_abs(1e-14);
    for (double& u : start)
        u = std::clamp(u, 0.0, 1.0);
    double value = 0.0;
    try {
        opt.optimize(start, value);
    } catch (const std::exception&) {
        // Round-off limits and the like end a run early; the tracked best stands.
    }
}

}  // namespace

BoxMinimum minimiseOverUnitBox(std::size_t dimensions,
                               const std::function<double(std::span<const double>)>& f,
                               const std::vector<std::vector<double>>& starts) {
    Tracked tracked{&f, {{}, std::numeric_limits<double>::infinity()}};
    if (dimensions == 0) {
        tracked.best.value = f({});
        return tracked.best;
    }
    const int n = static_cast<int>(dimensions);
    runOptimizer(nlopt::GN_DIRECT_L, dimensions, tracked, std::vector<double>(dimensions, 0.5),
                 kGlobalEvaluationsBase + kGlobalEvaluationsPerDimension * n);
    std::vector<std::vector<double>> localStarts = {tracked.best.unit};
    for (const std::vector<double>& s : starts) {
        if (s.size() == dimensions) localStarts.push_back(s);
    }
    const nlopt::algorithm local = dimensions >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_NELDERMEAD;
    for (const std::vector<double>& s : localStarts)
        runOptimizer(local, dimensions, tracked, s, kLocalEvaluationsPerDimension * n);
    return tracked.best;
}

SurrogateAnswer searchAnswer(const Surrogate& surrogate, std::span<const TargetSpec> targets,
                             std::span<const double> weights, const SearchSpace& space,
                             double confiningPa, const std::vector<ParticleParameters>& starts) {
    double weightSum = 0.0;
    for (double w : weights)
        weightSum += w;
    auto objective = [&](const ParticleParameters& p) {
        const std::vector<double> predicted = surrogate.predict(p, confiningPa);
        double sum = 0.0;
        for (std::size_t t = 0; t < targets.size(); ++t) {
            if (weights[t] <= 0.0) continue;
            sum += weights[t] * targetLoss(normalisedError(targets[t], predicted[t]));
        }
        return sum;
    };
    auto penalised = [&](std::span<const double> u) {
        double penalty = 0.0;
        for (std::size_t k = 0; k < u.size(); ++k) {
            if (space.free()[k] == kRolling) {
                penalty += kRollingPenalty * u[k] * u[k];
            } else {
                penalty += kCentrePenalty * (u[k] - 0.5) * (u[k] - 0.5);
            }
        }
        return objective(space.parameters(u)) + weightSum * penalty;
    };
    std::vector<std::vector<double>> unitStarts;
    for (const ParticleParameters& p : starts)
        unitStarts.push_back(space.unit(p));
    const BoxMinimum best = minimiseOverUnitBox(space.size(), penalised, unitStarts);
    SurrogateAnswer answer;
    answer.parameters = space.parameters(best.unit);
    answer.predicted = surrogate.predict(answer.parameters, confiningPa);
    return answer;
}

TargetRange surrogateRange(const Surrogate& surrogate, std::size_t target, const SearchSpace& space,
                           double confiningPa) {
    const TargetSurrogate& model = surrogate.target(target);
    auto signedValue = [&](double sign) {
        return [&model, &space, confiningPa, sign](std::span<const double> u) {
            return sign * model.predict(space.parameters(u), confiningPa);
        };
    };
    const BoxMinimum low = minimiseOverUnitBox(space.size(), signedValue(1.0), {});
    const BoxMinimum high = minimiseOverUnitBox(space.size(), signedValue(-1.0), {});
    TargetRange range;
    range.argMin = space.parameters(low.unit);
    range.argMax = space.parameters(high.unit);
    range.min = low.value;
    range.max = -high.value;
    return range;
}

}  // namespace graincal::calibration::detail

#include "verification.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "statistics.hpp"

namespace graincal::calibration::detail {

bool sameRequest(const MeasurementRequest& a, const MeasurementRequest& b) {
    const ParticleParameters& p = a.parameters;
    const ParticleParameters& q = b.parameters;
    return a.seed == b.seed && a.fidelity == b.fidelity && a.test == b.test &&
           a.confiningPa == b.confiningPa && p.frictionDeg == q.frictionDeg &&
           p.youngModulusPa == q.youngModulusPa && p.poissonRatio == q.poissonRatio &&
           p.rollingResistance == q.rollingResistance;
}

bool sameParameters(const ParticleParameters& p, const ParticleParameters& q) {
    return p.frictionDeg == q.frictionDeg && p.youngModulusPa == q.youngModulusPa &&
           p.poissonRatio == q.poissonRatio && p.rollingResistance == q.rollingResistance;
}

Verification summarise(std::span<const TargetSpec> targets, const ParticleParameters& parameters,
                       std::vector<double> predicted, std::vector<Measurement> runs) {
    Verification v;
    v.parameters = parameters;
    v.predicted = std::move(predicted);
    v.runs = std::move(runs);
    bool complete = true;
    for (const TargetSpec& t : targets) {
        std::vector<double> values;
        for (const Measurement& m : v.runs) {
            if (const std::optional<double> value = observedValue(t, m.response))
                values.push_back(*value);
        }
        double mean = std::numeric_limits<double>::quiet_NaN();
        double scatter = 0.0;
        if (!values.empty()) {
            mean = 0.0;
            for (double x : values)
                mean += x;
            mean /= static_cast<double>(values.size());
            if (values.size() >= 2) {
                for (double x : values)
                    scatter += (x - mean) * (x - mean);
                scatter = std::sqrt(scatter / static_cast<double>(values.size() - 1));
            }
        }
        complete = complete && (!calibrated(t) || !values.empty());
        v.mean.push_back(mean);
        v.scatter.push_back(scatter);
        v.count.push_back(static_cast<int>(values.size()));
    }
    if (complete) {
        v.error = weightedError(targets, v.mean);
        v.allWithin = true;
        for (std::size_t i = 0; i < targets.size(); ++i)
            v.allWithin =
                v.allWithin && (!calibrated(targets[i]) || withinTolerance(targets[i], v.mean[i]));
    }
    for (const Measurement& m : v.runs) {
        if (!m.response.ok && v.failure.empty()) v.failure = m.response.reason;
    }
    return v;
}

namespace {

// More replicates than this settle nothing a calibration can afford: "no number would".
constexpr int kMostReplicates = 10000;

}  // namespace

TargetVerdict judgeTarget(const TargetSpec& target, double mean, int count,
                          const PooledVariance& scatter, double fallbackVariance, double level) {
    TargetVerdict verdict;
    if (count <= 0 || !std::isfinite(mean)) {
        verdict.standardError = std::numeric_limits<double>::quiet_NaN();
        verdict.replicatesToSettle = -1;
        verdict.grainsFactorToSettle = std::numeric_limits<double>::quiet_NaN();
        return verdict;
    }
    const bool pooled = scatter.degreesOfFreedom >= 1.0;
    const double variance = pooled ? scatter.variance : fallbackVariance;
    const double degrees = pooled ? scatter.degreesOfFreedom : 1.0;
    // The relative error of E has the log scatter as its relative standard error.
    const double scale = isModulus(target.kind) ? mean / target.value : 1.0;
    const double deviation = scale * std::sqrt(variance);
    verdict.standardError = deviation / std::sqrt(static_cast<double>(count));
    verdict.degreesOfFreedom = degrees;
    const double error = std::abs(reportedError(target, mean));
    const double t = studentQuantile(level, degrees);
    const double slack = 1e-12 * target.tolerance;
    if (error + t * verdict.standardError <= target.tolerance + slack) {
        verdict.settled = Settlement::Within;
    } else if (error - t * verdict.standardError > target.tolerance) {
        verdict.settled = Settlement::Outside;
    }
    if (verdict.settled != Settlement::Unsettled) return verdict;

    // What would settle it on the side its mean is on, the mean and scatter staying as they are.
    const double margin = std::abs(target.tolerance - error);
    if (!(margin > slack) || !(deviation > 0.0)) {
        verdict.replicatesToSettle = -1;
        verdict.grainsFactorToSettle = std::numeric_limits<double>::quiet_NaN();
        return verdict;
    }
    // t·s/√n falls with n (t with the degrees of freedom the new replicates add): bisect.
    auto settles = [&](int n) {
        const double more = degrees + (n - count);
        return studentQuantile(level, more) * deviation / std::sqrt(static_cast<double>(n)) <
               margin;
    };
    verdict.replicatesToSettle = -1;
    if (settles(kMostReplicates)) {
        int low = count;  // does not settle
        int high = kMostReplicates;
        while (high - low > 1) {
            const int middle = low + (high - low) / 2;
            (settles(middle) ? high : low) = middle;
        }
        verdict.replicatesToSettle = high;
    }
    const double ratio = t * verdict.standardError / margin;
    verdict.grainsFactorToSettle = ratio * ratio;
    return verdict;
}

std::pair<double, double> toleranceBand(const TargetSpec& t, const ParticleParameters& p) {
    if (isModulus(t.kind)) {
        const double low = t.value * (1.0 - t.tolerance);
        return {
            low > 0.0 ? std::log(low / p.youngModulusPa) : -std::numeric_limits<double>::infinity(),
            std::log(t.value * (1.0 + t.tolerance) / p.youngModulusPa)};
    }
    return {t.value - t.tolerance, t.value + t.tolerance};
}

double probabilityBetween(const KrigingPrediction& post, double low, double high) {
    const double s = std::sqrt(post.variance);
    if (!(s > 0.0)) return post.mean >= low && post.mean <= high ? 1.0 : 0.0;
    return std::max(0.0, studentCdf((high - post.mean) / s, post.degreesOfFreedom) -
                             studentCdf((low - post.mean) / s, post.degreesOfFreedom));
}

TargetVerdict judgeByModel(const TargetSpec& target, const ModelJudgement& j, double level) {
    TargetVerdict verdict;
    const double s = std::sqrt(j.posterior.variance);
    verdict.standardError = s;  // the model variable's scale: relative for E (ln)
    verdict.degreesOfFreedom = j.posterior.degreesOfFreedom;
    const double p = probabilityBetween(j.posterior, j.band.first, j.band.second);
    const bool demWithin = j.demCount >= j.replicates && std::isfinite(j.demMean) &&
                           withinTolerance(target, j.demMean);
    const bool demOutside =
        j.demCount == 0 || (std::isfinite(j.demMean) && !withinTolerance(target, j.demMean));
    // Outside: the model is as sure that the expected response is beyond one edge (not merely
    // that it misses a band too narrow for the scatter to settle).
    const double above =
        probabilityBetween(j.posterior, j.band.second, std::numeric_limits<double>::infinity());
    const double below =
        probabilityBetween(j.posterior, -std::numeric_limits<double>::infinity(), j.band.first);
    if (p >= level && demWithin) {
        verdict.settled = Settlement::Within;
    } else if (std::max(above, below) >= level && demOutside && j.demCount > 0) {
        verdict.settled = Settlement::Outside;
    }
    verdict.replicatesToSettle = 0;
    verdict.grainsFactorToSettle = 1.0;
    if (verdict.settled != Settlement::Unsettled) return verdict;

    // The location's distance to the nearer edge, and the scale that would settle it there.
    const double m = j.posterior.mean;
    const double margin = std::min(std::abs(m - j.band.first), std::abs(j.band.second - m));
    const double t = studentQuantile(level, j.posterior.degreesOfFreedom);
    if (!(margin > 1e-12) || !(s > 0.0) || !(j.replicateVariance > 0.0)) {
        verdict.replicatesToSettle = -1;
        verdict.grainsFactorToSettle = std::numeric_limits<double>::quiet_NaN();
        return verdict;
    }
    const double wanted = margin / t;  // the scale that settles it
    // s² ≈ V / n_eff: the runs' worth the location already rests on, and what it would need.
    const double have = j.replicateVariance / (s * s);
    const double need = j.replicateVariance / (wanted * wanted);
    const double more = std::max(0.0, need - have);
    constexpr double kMostReplicates = 10000.0;
    verdict.replicatesToSettle =
        j.demCount + more > kMostReplicates
            ? -1
            : std::max(j.replicates, j.demCount + std::max(1, static_cast<int>(std::ceil(more))));
    const double ratio = s / wanted;
    verdict.grainsFactorToSettle = ratio * ratio;
    return verdict;
}

}  // namespace graincal::calibration::detail

#include "calibration_verification.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace graincal::optimizer::detail {

bool sameRequest(const MeasurementRequest& a, const MeasurementRequest& b) {
    const ParticleParameters& p = a.parameters;
    const ParticleParameters& q = b.parameters;
    return a.seed == b.seed && a.confiningPa == b.confiningPa && p.frictionDeg == q.frictionDeg &&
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

bool missMayBeNoise(std::span<const TargetSpec> targets, const Verification& v,
                    double standardErrors) {
    if (v.allWithin || !std::isfinite(v.error)) return false;
    if (*std::min_element(v.count.begin(), v.count.end()) < 2) return false;
    for (std::size_t t = 0; t < targets.size(); ++t) {
        const TargetSpec& spec = targets[t];
        if (!calibrated(spec)) continue;
        const double scatter =
            spec.kind == TargetKind::Modulus ? v.scatter[t] / v.mean[t] : v.scatter[t];
        const double allowed = spec.tolerance + standardErrors * scatter / std::sqrt(v.count[t]);
        if (std::abs(reportedError(spec, v.mean[t])) > allowed) return false;
    }
    return true;
}

}  // namespace graincal::optimizer::detail

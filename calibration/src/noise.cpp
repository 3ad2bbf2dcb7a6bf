#include "noise.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace graincal::calibration::detail {

Location surrogateLocation(const ParticleParameters& p, double confiningPa) {
    Location z;
    z << p.frictionDeg / 30.0, std::log10(confiningPa / p.youngModulusPa), p.poissonRatio / 0.25,
        p.rollingResistance / 0.1;
    return z;
}

std::vector<MeasuredPoint> groupByPoint(const TargetSpec& target,
                                        std::span<const Measurement> data) {
    using Key = std::tuple<double, double, double, double, double>;
    std::map<Key, std::size_t> index;
    std::vector<MeasuredPoint> points;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const Measurement& m = data[i];
        const std::optional<double> value = observedValue(target, m.response);
        if (!value || !(m.request.confiningPa > 0.0) ||
            !(m.request.parameters.youngModulusPa > 0.0))
            continue;
        const ParticleParameters& p = m.request.parameters;
        const Key key{p.frictionDeg, p.youngModulusPa, p.poissonRatio, p.rollingResistance,
                      m.request.confiningPa};
        auto [it, fresh] = index.emplace(key, points.size());
        if (fresh) points.push_back({p, m.request.confiningPa, {}, {}, i});
        MeasuredPoint& point = points[it->second];
        point.values.push_back(modelVariable(target, *value, p));
        point.seeds.push_back(m.request.seed);
        point.latest = i;
    }
    return points;
}

ReplicateGroup summarise(const MeasuredPoint& point) {
    ReplicateGroup g;
    g.z = surrogateLocation(point.parameters, point.confiningPa);
    g.count = static_cast<int>(point.values.size());
    for (double v : point.values)
        g.mean += v;
    g.mean /= g.count;
    for (double v : point.values)
        g.sumOfSquares += (v - g.mean) * (v - g.mean);
    return g;
}

NoiseModel::NoiseModel(const TargetSpec& target, std::span<const Measurement> data)
    : length_(kLength) {
    for (const MeasuredPoint& p : groupByPoint(target, data))
        groups_.push_back(summarise(p));
}

NoiseModel::NoiseModel(std::vector<ReplicateGroup> groups, double priorVariance,
                       double priorDegrees, double length)
    : groups_(std::move(groups)),
      priorVariance_(priorVariance),
      priorDegrees_(priorDegrees),
      length_(length) {}

PooledVariance NoiseModel::pooled(const Location& z) const {
    double squares = 0.0;
    double degrees = 0.0;
    for (const ReplicateGroup& g : groups_) {
        if (g.count < 2) continue;
        const double w = std::exp(-0.5 * (z - g.z).squaredNorm() / (length_ * length_));
        squares += w * g.sumOfSquares;
        degrees += w * (g.count - 1);
    }
    return {degrees > 0.0 ? squares / degrees : 0.0, degrees};
}

double NoiseModel::variance(const Location& z) const {
    const PooledVariance data = pooled(z);
    const double degrees = priorDegrees_ + data.degreesOfFreedom;
    if (!(degrees > 0.0)) return priorVariance_;
    return (priorDegrees_ * priorVariance_ + data.variance * data.degreesOfFreedom) / degrees;
}

}  // namespace graincal::calibration::detail

#include "space.hpp"

#include <algorithm>
#include <cmath>

namespace graincal::calibration::detail {

Coordinates toCoordinates(const ParticleParameters& parameters) {
    return {parameters.frictionDeg, std::log(parameters.youngModulusPa), parameters.poissonRatio,
            parameters.rollingResistance};
}

ParticleParameters toParameters(const Coordinates& coordinates) {
    ParticleParameters parameters;
    parameters.frictionDeg = coordinates[kFriction];
    parameters.youngModulusPa = std::exp(coordinates[kLogModulus]);
    parameters.poissonRatio = coordinates[kPoisson];
    parameters.rollingResistance = coordinates[kRolling];
    return parameters;
}

std::string boundsName(int dimension) {
    switch (dimension) {
        case kFriction:
            return "bounds.friction_deg";
        case kLogModulus:
            return "bounds.E_MPa";
        case kPoisson:
            return "bounds.poisson";
        default:
            return "bounds.rolling_resistance";
    }
}

SearchSpace::SearchSpace(const ParameterBounds& bounds)
    : lowerModulusPa_(bounds.youngModulusPa[0]), upperModulusPa_(bounds.youngModulusPa[1]) {
    ParticleParameters low;
    low.frictionDeg = bounds.frictionDeg[0];
    low.youngModulusPa = bounds.youngModulusPa[0];
    low.poissonRatio = bounds.poissonRatio[0];
    low.rollingResistance = bounds.rollingResistance[0];
    ParticleParameters high;
    high.frictionDeg = bounds.frictionDeg[1];
    high.youngModulusPa = bounds.youngModulusPa[1];
    high.poissonRatio = bounds.poissonRatio[1];
    high.rollingResistance = bounds.rollingResistance[1];
    lower_ = toCoordinates(low);
    upper_ = toCoordinates(high);
    for (int d = 0; d < kDimensionCount; ++d) {
        if (isFree(d)) free_.push_back(d);
    }
}

ParticleParameters SearchSpace::parameters(std::span<const double> unit) const {
    Coordinates c = lower_;
    for (std::size_t k = 0; k < free_.size(); ++k) {
        const int d = free_[k];
        const double u = std::clamp(unit[k], 0.0, 1.0);
        c[d] = lower_[d] + u * (upper_[d] - lower_[d]);
    }
    ParticleParameters p = toParameters(c);
    // exp(ln E) can miss E by an ulp: keep the bounds' own values where the point sits on them.
    if (c[kLogModulus] <= lower_[kLogModulus]) {
        p.youngModulusPa = lowerModulusPa_;
    } else if (c[kLogModulus] >= upper_[kLogModulus]) {
        p.youngModulusPa = upperModulusPa_;
    }
    return p;
}

std::vector<double> SearchSpace::unit(const ParticleParameters& parameters) const {
    const Coordinates c = toCoordinates(parameters);
    std::vector<double> u(free_.size());
    for (std::size_t k = 0; k < free_.size(); ++k) {
        const int d = free_[k];
        u[k] = (c[d] - lower_[d]) / (upper_[d] - lower_[d]);
    }
    return u;
}

bool SearchSpace::contains(const ParticleParameters& parameters, double slack) const {
    const Coordinates c = toCoordinates(parameters);
    for (int d = 0; d < kDimensionCount; ++d) {
        const double range = upper_[d] - lower_[d];
        const double margin = isFree(d) ? slack * range : 1e-9 * std::max(1.0, std::abs(c[d]));
        if (c[d] < lower_[d] - margin || c[d] > upper_[d] + margin) return false;
    }
    return true;
}

}  // namespace graincal::calibration::detail

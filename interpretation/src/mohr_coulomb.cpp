#include "graincal/interpretation/mohr_coulomb.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/linear_regression.hpp"
#include "graincal/interpretation/mobilised_friction.hpp"

namespace graincal::interpretation {

MohrCoulombEnvelope fitMohrCoulomb(std::span<const double> sigma3Pa,
                                   std::span<const double> sigma1Pa,
                                   const MohrCoulombOptions& options) {
    detail::requireSameLength("sigma3Pa", sigma3Pa, "sigma1Pa", sigma1Pa);
    detail::requireAtLeast("sigma3Pa", sigma3Pa, 1, "to define a failure envelope");
    detail::requirePositive("sigma3Pa", sigma3Pa);
    detail::requireFinite("sigma1Pa", sigma1Pa);
    for (std::size_t i = 0; i < sigma1Pa.size(); ++i) {
        if (sigma1Pa[i] < sigma3Pa[i]) {
            throw std::invalid_argument("sigma1Pa[" + std::to_string(i) +
                                        "] = " + detail::formatNumber(sigma1Pa[i]) +
                                        " is below sigma3Pa[" + std::to_string(i) + "]");
        }
    }
    MohrCoulombEnvelope envelope;
    if (sigma3Pa.size() == 1) {
        envelope.frictionAngleDeg = mobilisedFrictionAngleDeg(sigma1Pa[0], sigma3Pa[0]);
        envelope.fromSingleTest = true;
        envelope.cohesionAssumedZero = true;
        envelope.quality.ok = true;
        envelope.quality.pointCount = 1;
        envelope.quality.parameterCount = 1;
        envelope.quality.message =
            "single test: friction angle is the mobilised one, cohesion assumed zero";
        return envelope;
    }
    std::vector<double> s(sigma3Pa.size());
    std::vector<double> t(sigma3Pa.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i] = 0.5 * (sigma1Pa[i] + sigma3Pa[i]);
        t[i] = 0.5 * (sigma1Pa[i] - sigma3Pa[i]);
    }
    const LinearFit line = options.throughOrigin ? fitLineThroughOrigin(s, t) : fitLine(s, t);
    envelope.cohesionAssumedZero = options.throughOrigin;
    envelope.quality = line.quality;
    if (!line.quality.ok) return envelope;
    if (!(line.slope > 0.0 && line.slope < 1.0)) {
        envelope.quality.ok = false;
        envelope.quality.message = "slope of t on s is " + detail::formatNumber(line.slope) +
                                   ", not the sine of a friction angle between 0° and 90°";
        return envelope;
    }
    const double phi = std::asin(line.slope);
    envelope.frictionAngleDeg = phi * 180.0 / std::numbers::pi;
    envelope.cohesionPa = line.intercept / std::cos(phi);
    if (envelope.cohesionPa < 0.0) {
        envelope.quality.message =
            "negative cohesion: the envelope curves or the tests scatter; consider "
            "throughOrigin";
    }
    return envelope;
}

}  // namespace graincal::interpretation

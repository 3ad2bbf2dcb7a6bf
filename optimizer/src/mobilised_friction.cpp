#include "graincal/optimizer/mobilised_friction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "validation.hpp"

namespace graincal::optimizer {

double mobilisedFrictionAngleFromDeviatorDeg(double deviatorPa, double sigma3Pa) {
    detail::requirePositive("sigma3Pa", sigma3Pa);
    if (!(deviatorPa >= 0.0) || !std::isfinite(deviatorPa)) {
        throw std::invalid_argument("deviatorPa = " + detail::formatNumber(deviatorPa) +
                                    " must be non-negative and finite");
    }
    return std::asin(deviatorPa / (deviatorPa + 2.0 * sigma3Pa)) * 180.0 / std::numbers::pi;
}

double mobilisedFrictionAngleDeg(double sigma1Pa, double sigma3Pa) {
    detail::requirePositive("sigma3Pa", sigma3Pa);
    if (!(sigma1Pa >= sigma3Pa) || !std::isfinite(sigma1Pa)) {
        throw std::invalid_argument(
            "sigma1Pa = " + detail::formatNumber(sigma1Pa) +
            " must be finite and at least sigma3Pa = " + detail::formatNumber(sigma3Pa));
    }
    return mobilisedFrictionAngleFromDeviatorDeg(sigma1Pa - sigma3Pa, sigma3Pa);
}

MobilisedFriction mobilisedFriction(const DeviatorCurveFeatures& features, double confiningPa) {
    MobilisedFriction friction;
    friction.peakDeg =
        mobilisedFrictionAngleFromDeviatorDeg(std::max(features.peakDeviatorPa, 0.0), confiningPa);
    friction.residualDeg = mobilisedFrictionAngleFromDeviatorDeg(
        std::max(features.residualDeviatorPa, 0.0), confiningPa);
    return friction;
}

}  // namespace graincal::optimizer

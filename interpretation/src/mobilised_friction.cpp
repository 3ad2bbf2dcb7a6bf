#include "graincal/interpretation/mobilised_friction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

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

MeasuredPeak measuredPeakFriction(std::span<const double> axialStrain,
                                  std::span<const double> sigma1Pa,
                                  std::span<const double> sigma3Pa, double halfWindow) {
    detail::requireSameLength("axialStrain", axialStrain, "sigma1Pa", sigma1Pa);
    detail::requireSameLength("axialStrain", axialStrain, "sigma3Pa", sigma3Pa);
    if (!(halfWindow >= 0.0))
        throw std::invalid_argument("halfWindow = " + detail::formatNumber(halfWindow) +
                                    " must be non-negative");
    const std::size_t n = axialStrain.size();
    auto usable = [&](std::size_t k) {
        return sigma3Pa[k] > 0.0 && std::isfinite(sigma1Pa[k]) && std::isfinite(sigma3Pa[k]);
    };
    MeasuredPeak peak;
    for (std::size_t k = 0; k < n; ++k) {
        if (!usable(k)) continue;
        double sum = 0.0;
        int count = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (usable(j) && std::abs(axialStrain[j] - axialStrain[k]) <= halfWindow) {
                sum += sigma1Pa[j] / sigma3Pa[j];
                ++count;
            }
        }
        const double ratio = sum / count;
        if (ratio >= 1.0 && (!peak.ok || ratio > peak.stressRatio)) {
            peak.ok = true;
            peak.stressRatio = ratio;
            peak.axialStrain = axialStrain[k];
            peak.index = k;
        }
    }
    if (peak.ok)
        peak.frictionDeg = std::asin((peak.stressRatio - 1.0) / (peak.stressRatio + 1.0)) * 180.0 /
                           std::numbers::pi;
    return peak;
}

MobilisedFriction mobilisedFriction(const DeviatorCurveFeatures& features, double confiningPa) {
    MobilisedFriction friction;
    friction.peakDeg =
        mobilisedFrictionAngleFromDeviatorDeg(std::max(features.peakDeviatorPa, 0.0), confiningPa);
    friction.residualDeg = mobilisedFrictionAngleFromDeviatorDeg(
        std::max(features.residualDeviatorPa, 0.0), confiningPa);
    return friction;
}

}  // namespace graincal::interpretation

#include "graincal/interpretation/oedometer_curve.hpp"

#include <cmath>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::optimizer {

std::vector<OedometricModulus> oedometricModuli(std::span<const double> verticalStressPa,
                                                std::span<const double> verticalStrain) {
    detail::requireSameLength("verticalStressPa", verticalStressPa, "verticalStrain",
                              verticalStrain);
    detail::requireAtLeast("verticalStressPa", verticalStressPa, 2, "for a modulus");
    detail::requirePositive("verticalStressPa", verticalStressPa);
    detail::requireIncreasing("verticalStressPa", verticalStressPa);
    detail::requireFinite("verticalStrain", verticalStrain);
    std::vector<OedometricModulus> moduli;
    for (std::size_t k = 0; k + 1 < verticalStressPa.size(); ++k) {
        const double strainIncrement = verticalStrain[k + 1] - verticalStrain[k];
        if (!(strainIncrement > 0.0)) continue;
        moduli.push_back({std::sqrt(verticalStressPa[k] * verticalStressPa[k + 1]),
                          (verticalStressPa[k + 1] - verticalStressPa[k]) / strainIncrement, k,
                          k + 1});
    }
    return moduli;
}

std::vector<double> earthPressureCoefficients(std::span<const double> verticalStressPa,
                                              std::span<const double> lateralStressPa) {
    detail::requireSameLength("verticalStressPa", verticalStressPa, "lateralStressPa",
                              lateralStressPa);
    detail::requirePositive("verticalStressPa", verticalStressPa);
    detail::requireFinite("lateralStressPa", lateralStressPa);
    std::vector<double> k0(verticalStressPa.size());
    for (std::size_t i = 0; i < k0.size(); ++i)
        k0[i] = lateralStressPa[i] / verticalStressPa[i];
    return k0;
}

OedometerInterpretation interpretOedometer(const OedometerCurve& curve,
                                           const OedometerOptions& options) {
    const std::span<const double> stress(curve.verticalStressPa);
    detail::requireSameLength("verticalStressPa", stress, "verticalStrain", curve.verticalStrain);
    detail::requireSameLength("verticalStressPa", stress, "voidRatio", curve.voidRatio);
    if (!curve.lateralStressPa.empty()) {
        detail::requireSameLength("verticalStressPa", stress, "lateralStressPa",
                                  curve.lateralStressPa);
    }

    OedometerInterpretation result;
    result.strainIndices =
        strainCompressionIndices(stress, curve.verticalStrain, options.virginWindow);
    result.voidRatioIndices =
        voidRatioCompressionIndices(stress, curve.voidRatio, options.virginWindow);
    if (result.strainIndices.ok) {
        result.preconsolidationFromStrain = pachecoSilvaFromStrain(
            stress, curve.verticalStrain, result.strainIndices.virginLine, options.initialStrain);
    } else {
        result.preconsolidationFromStrain.message =
            "no virgin line: " + result.strainIndices.message;
    }
    if (result.voidRatioIndices.ok) {
        result.preconsolidationFromVoidRatio = pachecoSilvaFromVoidRatio(
            stress, curve.voidRatio, result.voidRatioIndices.virginLine, options.initialVoidRatio);
    } else {
        result.preconsolidationFromVoidRatio.message =
            "no virgin line: " + result.voidRatioIndices.message;
    }

    result.moduli = oedometricModuli(stress, curve.verticalStrain);
    result.skippedModulusIntervals = stress.size() - 1 - result.moduli.size();
    if (result.moduli.size() >= 2) {
        std::vector<double> modulusStress;
        std::vector<double> modulus;
        for (const OedometricModulus& m : result.moduli) {
            modulusStress.push_back(m.stressPa);
            modulus.push_back(m.modulusPa);
        }
        result.modulusLaw = fitJanbu(modulusStress, modulus, options.atmosphericPressurePa);
    } else {
        result.modulusLaw.atmosphericPressurePa = options.atmosphericPressurePa;
        result.modulusLaw.quality.pointCount = result.moduli.size();
        result.modulusLaw.quality.message = "fewer than two stages with increasing strain";
    }

    if (!curve.lateralStressPa.empty()) {
        result.earthPressureCoefficient = earthPressureCoefficients(stress, curve.lateralStressPa);
    }
    result.softGrainFlags =
        flagSoftGrains(stress, curve.voidRatio, curve.overlapRatio, options.overlapLimit);
    return result;
}

}  // namespace graincal::optimizer

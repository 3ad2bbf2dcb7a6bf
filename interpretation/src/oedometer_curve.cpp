#include "graincal/interpretation/oedometer_curve.hpp"

#include <cmath>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {
namespace {

// Pacheco Silva on the virgin line the indices found (`fit`), or why there is none.
template <class Fit>
PachecoSilvaResult onVirginLine(const CompressionIndices& indices, Fit fit) {
    if (indices.ok) return fit(indices.virginLine);
    PachecoSilvaResult none;
    none.message = "no virgin line: " + indices.message;
    return none;
}

}  // namespace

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
    result.preconsolidationFromStrain =
        onVirginLine(result.strainIndices, [&](const SemiLogLine& virginLine) {
            return pachecoSilvaFromStrain(stress, curve.verticalStrain, virginLine,
                                          options.initialStrain);
        });
    result.preconsolidationFromVoidRatio =
        onVirginLine(result.voidRatioIndices, [&](const SemiLogLine& virginLine) {
            return pachecoSilvaFromVoidRatio(stress, curve.voidRatio, virginLine,
                                             options.initialVoidRatio);
        });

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

}  // namespace graincal::interpretation

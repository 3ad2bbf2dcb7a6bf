#include "graincal/interpretation/pacheco_silva.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

namespace {

/// The curve as c(log10 σ) with c = sign · y growing with compression.
struct Curve {
    std::vector<double> logStress;
    std::vector<double> compression;

    double at(double x) const {
        for (std::size_t i = 0; i + 1 < logStress.size(); ++i) {
            if (x <= logStress[i + 1]) {
                const double t = (x - logStress[i]) / (logStress[i + 1] - logStress[i]);
                return compression[i] + t * (compression[i + 1] - compression[i]);
            }
        }
        return compression.back();
    }
};

PachecoSilvaResult construct(const Curve& curve, const SemiLogLine& virginLine, double sign,
                             double initialValue) {
    PachecoSilvaResult result;
    if (curve.logStress.size() < 2) {
        result.message = "fewer than two usable stages";
        return result;
    }
    const double slope = sign * virginLine.slopePerDecade;
    if (!(slope > 0.0) || !std::isfinite(slope)) {
        result.message = "the virgin line does not compress (slope " +
                         detail::formatNumber(virginLine.slopePerDecade) + " per decade)";
        return result;
    }
    const double anchorX = std::log10(virginLine.anchorStressPa);
    const double anchorC = sign * virginLine.anchorValue;
    const auto lineX = [&](double c) { return anchorX + (c - anchorC) / slope; };

    const double initialC = sign * initialValue;
    const double xA = lineX(initialC);
    if (xA > curve.logStress.back()) {
        result.message = "the virgin line meets the initial level beyond the last stage";
        return result;
    }
    result.beforeFirstStage = xA < curve.logStress.front();
    const double cB = result.beforeFirstStage ? curve.compression.front() : curve.at(xA);
    const double xC = lineX(cB);

    result.a = {std::pow(10.0, xA), sign * initialC};
    result.b = {std::pow(10.0, xA), sign * cB};
    result.c = {std::pow(10.0, xC), sign * cB};
    result.preconsolidationStressPa = result.c.stressPa;
    result.ok = true;
    if (result.beforeFirstStage) {
        result.message = "A lies before the first stage: B taken at the first stage";
    }
    return result;
}

void validate(std::span<const double> verticalStressPa, std::string_view valueName,
              std::span<const double> values, const SemiLogLine& virginLine) {
    detail::requireSameLength("verticalStressPa", verticalStressPa, valueName, values);
    detail::requireAtLeast("verticalStressPa", verticalStressPa, 2,
                           "for the Pacheco Silva construction");
    detail::requirePositive("verticalStressPa", verticalStressPa);
    detail::requireIncreasing("verticalStressPa", verticalStressPa);
    detail::requireFinite(valueName, values);
    detail::requirePositive("virginLine.anchorStressPa", virginLine.anchorStressPa);
}

}  // namespace

PachecoSilvaResult pachecoSilvaFromStrain(std::span<const double> verticalStressPa,
                                          std::span<const double> verticalStrain,
                                          const SemiLogLine& virginLine, double initialStrain) {
    validate(verticalStressPa, "verticalStrain", verticalStrain, virginLine);
    Curve curve;
    for (std::size_t i = 0; i < verticalStressPa.size(); ++i) {
        curve.logStress.push_back(std::log10(verticalStressPa[i]));
        curve.compression.push_back(verticalStrain[i]);
    }
    return construct(curve, virginLine, 1.0, initialStrain);
}

PachecoSilvaResult pachecoSilvaFromVoidRatio(std::span<const double> verticalStressPa,
                                             std::span<const double> voidRatio,
                                             const SemiLogLine& virginLine,
                                             std::optional<double> initialVoidRatio) {
    validate(verticalStressPa, "voidRatio", voidRatio, virginLine);
    Curve curve;
    for (std::size_t i = 0; i < verticalStressPa.size(); ++i) {
        if (!(voidRatio[i] > 0.0)) continue;
        curve.logStress.push_back(std::log10(verticalStressPa[i]));
        curve.compression.push_back(-voidRatio[i]);
    }
    if (curve.logStress.empty()) {
        PachecoSilvaResult result;
        result.message = "no stage has e > 0";
        return result;
    }
    return construct(curve, virginLine, -1.0, initialVoidRatio.value_or(-curve.compression[0]));
}

}  // namespace graincal::interpretation

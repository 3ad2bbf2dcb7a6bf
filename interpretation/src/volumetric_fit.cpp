#include "graincal/interpretation/volumetric_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "curve_extrema.hpp"
#include "curve_sketch.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/dilatancy.hpp"
#include "hyperbola_pulse_fit.hpp"

namespace graincal::interpretation {

namespace {

using detail::ParameterScale;

struct DataFeatures {
    double initialSlope;
    double residual;
    /// Largest |ε_v|, and that over the largest strain: the scales the bounds are relative to.
    double scale;
    double slopeScale;
    double contractionStrain;
};

/// Starting magnitudes of s and r: the data's initial slope or the one that reaches the
/// residual level early, each with the residual level as measured and half again.
template <class Visit>
void forEachHyperbolaStart(const detail::CurveSketch& sketch, const DataFeatures& data,
                           Visit visit) {
    const double residual = std::max(std::abs(data.residual), 0.05 * data.scale);
    for (double residualFactor : {1.0, 1.5}) {
        for (double slope : {std::abs(data.initialSlope), 4.0 * residual / sketch.strainMax}) {
            HyperbolaPulse start;
            start.hyperbolaSlope =
                std::clamp(slope, 2e-4 * data.slopeScale, 500.0 * data.slopeScale);
            start.hyperbolaAsymptote = residualFactor * residual;
            visit(start);
        }
    }
}

/// The transient pulse's extreme placed at the data's largest contraction (or early in the test
/// when there is none) for f ∈ {1, 2, 4}, with h solved linearly on the branch.
std::vector<HyperbolaPulse> transientStarts(const detail::CurveSketch& sketch,
                                            const DataFeatures& data, double sign) {
    const double strainMax = sketch.strainMax;
    std::vector<HyperbolaPulse> starts;
    forEachHyperbolaStart(sketch, data, [&](const HyperbolaPulse& hyperbola) {
        for (double f : {1.0, 2.0, 4.0}) {
            for (double extremeStrain :
                 {data.contractionStrain, 0.05 * strainMax, 0.2 * strainMax}) {
                if (!(extremeStrain > 0.0)) continue;
                HyperbolaPulse start = hyperbola;
                start.pulseExponent = f;
                start.pulseStrain = extremeStrain * std::pow(f, 1.0 / f);
                start.pulseAmplitude =
                    std::clamp(detail::pulseAmplitudeOnRemainder(
                                   sketch, sign * hyperbola.hyperbolaSlope,
                                   sign * hyperbola.hyperbolaAsymptote, start.pulseStrain, f),
                               -990.0 * data.slopeScale, 990.0 * data.slopeScale);
                starts.push_back(start);
            }
        }
    });
    return starts;
}

/// One fit of both models to the sketched data (validated by the caller).
VolumetricFit fitSketch(const detail::CurveSketch& sketch) {
    VolumetricFit fit;
    if (!(sketch.valueScale > 0.0)) {
        static_cast<HyperbolaPulseFit&>(fit) = detail::nothingToFit(
            sketch, "the volumetric strain is zero throughout: nothing to fit");
        return fit;
    }
    const std::size_t contraction = sketch.maximumIndex;
    const bool contractsFirst =
        sketch.smoothed[contraction] > 0.0 && contraction + 1 < sketch.strain.size();
    DataFeatures data;
    data.initialSlope = detail::initialSlope(sketch, contractsFirst ? contraction : 0, 0.5, 4);
    data.residual = sketch.tailMean;
    data.scale = sketch.valueScale;
    data.slopeScale = sketch.valueScale / sketch.strainMax;
    data.contractionStrain = contractsFirst ? sketch.strain[contraction] : 0.0;

    detail::HyperbolaPulseProblem problem;
    problem.slope = {1e-4 * data.slopeScale, 1e3 * data.slopeScale, ParameterScale::Logarithmic};
    problem.amplitude = {-1e3 * data.slopeScale, 1e3 * data.slopeScale, ParameterScale::Linear};
    problem.pulseSlots = detail::PulseSlots::StrainThenExponent;
    // Contractive (s, ε_res > 0) and dilative (s, ε_res < 0): the data decide the sign.
    problem.branchSigns = {1.0, -1.0};
    problem.hyperbolaStarts = [&](double) {
        std::vector<HyperbolaPulse> starts;
        forEachHyperbolaStart(sketch, data,
                              [&starts](const HyperbolaPulse& start) { starts.push_back(start); });
        return starts;
    };
    problem.pulseStarts = [&](double sign) { return transientStarts(sketch, data, sign); };
    static_cast<HyperbolaPulseFit&>(fit) = detail::fitHyperbolaPulse(sketch, problem);
    if (fit.quality.ok) fit.features = describeVolumetricCurve(fit.model, sketch.strainMax);
    return fit;
}

}  // namespace

double poissonRatioFromTriaxialSlope(double initialSlope) {
    return 0.5 * (1.0 - initialSlope);
}

double poissonRatioFromPlaneStrainSlope(double initialSlope) {
    return (1.0 - initialSlope) / (2.0 - initialSlope);
}

VolumetricCurveFeatures describeVolumetricCurve(const VolumetricModel& model,
                                                double maximumStrain) {
    detail::requirePositive("maximumStrain", maximumStrain);
    VolumetricCurveFeatures features;
    features.initialSlope = model.initialSlope();
    features.poissonTriaxial = poissonRatioFromTriaxialSlope(features.initialSlope);
    features.poissonPlaneStrain = poissonRatioFromPlaneStrainSlope(features.initialSlope);
    const detail::Extremum contraction = detail::maximumOnInterval(
        [&model](double e) { return model.value(e); }, 0.0, maximumStrain);
    features.maximumContraction = contraction.value;
    features.strainAtMaximumContraction = contraction.location;
    const detail::Extremum steepest = detail::minimumOnInterval(
        [&model](double e) { return model.slope(e); }, 0.0, maximumStrain);
    features.steepestDilativeSlope = steepest.value;
    features.strainAtSteepestDilation = steepest.location;
    features.dilatancyAngleDeg = dilatancyAngleDeg(steepest.value);
    features.dilates = steepest.value < 0.0;
    features.finalVolumetricStrain = model.value(maximumStrain);
    return features;
}

VolumetricFit fitVolumetricCurve(std::span<const double> axialStrain,
                                 std::span<const double> volumetricStrain) {
    detail::requireFittableCurve(axialStrain, "volumetricStrain", volumetricStrain, "volumetric");
    return detail::fitLeavingOutSpikes<VolumetricFit>(
        axialStrain, volumetricStrain, detail::sketchCurve(axialStrain, volumetricStrain),
        fitSketch);
}

}  // namespace graincal::interpretation

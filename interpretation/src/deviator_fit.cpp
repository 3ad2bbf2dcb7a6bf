#include "graincal/interpretation/deviator_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "curve_extrema.hpp"
#include "curve_sketch.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "hyperbola_pulse_fit.hpp"

namespace graincal::interpretation {

namespace {

using detail::ParameterScale;

HyperbolaPulse hyperbolaStart(double modulus, double residual) {
    HyperbolaPulse start;
    start.hyperbolaSlope = modulus;
    start.hyperbolaAsymptote = residual;
    return start;
}

std::vector<HyperbolaPulse> hyperbolaStarts(const detail::CurveSketch& sketch, double slopeGuess,
                                            double peak) {
    std::vector<HyperbolaPulse> starts;
    // The classical linearisation of Duncan & Chang: ε/q = 1/E_h + ε/σ_res is a straight line.
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, count = 0.0;
    for (std::size_t i = 0; i < sketch.strain.size(); ++i) {
        if (sketch.strain[i] > 0.0 && sketch.value[i] > 0.1 * peak) {
            const double y = sketch.strain[i] / sketch.value[i];
            sx += sketch.strain[i];
            sy += y;
            sxx += sketch.strain[i] * sketch.strain[i];
            sxy += sketch.strain[i] * y;
            count += 1.0;
        }
    }
    const double denominator = count * sxx - sx * sx;
    if (count >= 2.0 && denominator > 0.0) {
        const double slope = (count * sxy - sx * sy) / denominator;
        const double intercept = (sy - slope * sx) / count;
        if (slope > 0.0 && intercept > 0.0) {
            starts.push_back(hyperbolaStart(1.0 / intercept, 1.0 / slope));
        }
    }
    const double level = std::max(sketch.tailMean, 0.5 * peak);
    for (double k : {1.0, 3.0}) {
        for (double m : {1.0, 1.5})
            starts.push_back(hyperbolaStart(k * slopeGuess, m * level));
    }
    return starts;
}

/// A ladder of softening sharpnesses a, each with b placed so that the softening term peaks
/// near the data's peak and c solved linearly.
std::vector<HyperbolaPulse> softeningStarts(const detail::CurveSketch& sketch, double slopeGuess,
                                            double peak, double strainAtPeak) {
    const double residual = sketch.tailMean > 0.0 ? sketch.tailMean : 0.5 * peak;
    const double pulsePeakStrain = std::max(strainAtPeak, 0.02 * sketch.strainMax);
    std::vector<HyperbolaPulse> starts;
    for (double k : {1.0, 3.0}) {
        for (double share : {0.25, 0.6}) {
            for (double a : {1.0, 2.0, 4.0, 10.0}) {
                for (double shift : {0.6, 1.2}) {
                    HyperbolaPulse start = hyperbolaStart(share * k * slopeGuess, residual);
                    start.pulseExponent = a;
                    start.pulseStrain = shift * pulsePeakStrain * std::pow(a, 1.0 / a);
                    start.pulseAmplitude =
                        std::max(detail::pulseAmplitudeOnRemainder(sketch, start.hyperbolaSlope,
                                                                   residual, start.pulseStrain, a),
                                 1e-3 * slopeGuess);
                    starts.push_back(start);
                }
            }
        }
    }
    return starts;
}

/// One fit of both models to the sketched data (validated by the caller).
DeviatorFit fitSketch(const detail::CurveSketch& sketch) {
    DeviatorFit fit;
    const double peak = sketch.smoothed[sketch.maximumIndex];
    if (!(peak > 0.0)) {
        static_cast<HyperbolaPulseFit&>(fit) =
            detail::nothingToFit(sketch, "the deviator never becomes positive: nothing to fit");
        return fit;
    }
    const double strainAtPeak = sketch.strain[sketch.maximumIndex];
    const double slopeScale = sketch.valueScale / sketch.strainMax;
    double slopeGuess = detail::initialSlope(sketch, sketch.maximumIndex, 0.5, 2);
    if (!(slopeGuess > 0.0)) slopeGuess = peak / std::max(strainAtPeak, 1e-3 * sketch.strainMax);

    detail::HyperbolaPulseProblem problem;
    problem.slope = {1e-4 * slopeScale, 1e4 * slopeScale, ParameterScale::Logarithmic};
    problem.amplitude = {1e-8 * slopeScale, 1e4 * slopeScale, ParameterScale::Logarithmic};
    problem.pulseSlots = detail::PulseSlots::ExponentThenStrain;
    problem.hyperbolaStarts = [&](double) { return hyperbolaStarts(sketch, slopeGuess, peak); };
    problem.pulseStarts = [&](double) {
        return softeningStarts(sketch, slopeGuess, peak, strainAtPeak);
    };
    static_cast<HyperbolaPulseFit&>(fit) = detail::fitHyperbolaPulse(sketch, problem);
    if (fit.quality.ok) fit.features = describeDeviatorCurve(fit.model, sketch.strainMax);
    return fit;
}

}  // namespace

DeviatorCurveFeatures describeDeviatorCurve(const DeviatorModel& model, double maximumStrain) {
    detail::requirePositive("maximumStrain", maximumStrain);
    const auto q = [&model](double e) { return model.value(e); };
    DeviatorCurveFeatures features;
    features.initialTangentModulusPa = model.initialSlope();
    const detail::Extremum peak = detail::maximumOnInterval(q, 0.0, maximumStrain);
    features.peakDeviatorPa = peak.value;
    features.strainAtPeak = peak.location;
    features.residualDeviatorPa = q(maximumStrain);
    features.softens = features.residualDeviatorPa < 0.995 * features.peakDeviatorPa;
    features.asymptoticResidualPa = model.hyperbolaAsymptote;
    if (peak.value > 0.0 && peak.location > 0.0) {
        const double half = 0.5 * peak.value;
        features.strainAtHalfPeak = detail::firstUpCrossing(q, half, 0.0, peak.location);
        features.secantModulus50Pa = half / features.strainAtHalfPeak;
    }
    return features;
}

DeviatorFit fitDeviatorCurve(std::span<const double> axialStrain,
                             std::span<const double> deviatorPa) {
    detail::requireFittableCurve(axialStrain, "deviatorPa", deviatorPa, "deviator");
    const detail::CurveSketch sketch = detail::sketchCurve(axialStrain, deviatorPa);
    DeviatorFit fit =
        detail::fitLeavingOutSpikes<DeviatorFit>(axialStrain, deviatorPa, sketch, fitSketch);
    const auto rawPeak = std::max_element(sketch.value.begin(), sketch.value.end());
    fit.rawPeakDeviatorPa = *rawPeak;
    fit.rawStrainAtPeak = sketch.strain[static_cast<std::size_t>(rawPeak - sketch.value.begin())];
    return fit;
}

}  // namespace graincal::interpretation

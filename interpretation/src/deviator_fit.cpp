#include "graincal/interpretation/deviator_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "curve_extrema.hpp"
#include "curve_sketch.hpp"
#include "curve_terms.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "least_squares.hpp"
#include "spikes.hpp"

namespace graincal::optimizer {

namespace {

using detail::ParameterRange;
using detail::ParameterScale;

constexpr std::size_t kHyperbolaParameters = 2;
constexpr std::size_t kSofteningParameters = 5;

DeviatorModel hyperbolaFrom(const Eigen::VectorXd& p) {
    DeviatorModel model;
    model.hyperbolicModulusPa = p[0];
    model.residualStrengthPa = p[1];
    return model;
}

DeviatorModel softeningFrom(const Eigen::VectorXd& p) {
    DeviatorModel model = hyperbolaFrom(p);
    model.softeningModulusPa = p[2];
    model.softeningExponent = p[3];
    model.softeningStrain = p[4];
    return model;
}

detail::CurveModelFunctions hyperbolaFunctions() {
    return {[](double e, const Eigen::VectorXd& p) { return detail::hyperbola(e, p[0], p[1]); },
            [](double e, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> g) {
                detail::hyperbolaGradient(e, p[0], p[1], g[0], g[1]);
            }};
}

detail::CurveModelFunctions softeningFunctions() {
    return {[](double e, const Eigen::VectorXd& p) {
                return detail::hyperbola(e, p[0], p[1]) + p[2] * detail::pulseValue(e, p[4], p[3]);
            },
            [](double e, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> g) {
                detail::hyperbolaGradient(e, p[0], p[1], g[0], g[1]);
                const detail::PulseTerms pulse = detail::pulse(e, p[4], p[3]);
                g[2] = pulse.value;
                g[3] = p[2] * pulse.dExponent;
                g[4] = p[2] * pulse.dStrainScale;
            }};
}

/// Least-squares amplitude of the softening pulse on what the hyperbola leaves unexplained.
double softeningAmplitude(const detail::CurveSketch& sketch, double modulus, double residual,
                          double exponent, double strainScale) {
    double spp = 0.0;
    double spr = 0.0;
    for (std::size_t i = 0; i < sketch.strain.size(); ++i) {
        const double phi = detail::pulseValue(sketch.strain[i], strainScale, exponent);
        const double r = sketch.value[i] - detail::hyperbola(sketch.strain[i], modulus, residual);
        spp += phi * phi;
        spr += phi * r;
    }
    return spp > 0.0 ? spr / spp : 0.0;
}

struct Fitted {
    DeviatorModel model;
    FitQuality quality;
};

FitQuality qualityOf(const DeviatorModel& model, const detail::CurveSketch& sketch,
                     std::size_t parameterCount, const detail::LeastSquaresSolution& solution) {
    if (!solution.found) {
        FitQuality failed;
        failed.pointCount = sketch.strain.size();
        failed.parameterCount = parameterCount;
        failed.message = "no starting point gave a finite fit";
        return failed;
    }
    std::vector<double> predicted(sketch.strain.size());
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        predicted[i] = model.deviatorPa(sketch.strain[i]);
    }
    FitQuality quality = assessFit(sketch.value, predicted, parameterCount);
    if (quality.ok && !(quality.rSquared > 0.0)) {
        quality.ok = false;
        quality.message = std::isnan(quality.rSquared)
                              ? "the data have no spread: R² is undefined"
                              : "the model explains less than the mean of the data";
    } else if (quality.ok && !solution.converged) {
        quality.message = "Levenberg–Marquardt stopped on its evaluation budget";
    }
    return quality;
}

Fitted fitHyperbola(const detail::CurveSketch& sketch, double slopeScale, double slopeGuess,
                    double peak) {
    const std::vector<ParameterRange> ranges = {
        {1e-4 * slopeScale, 1e4 * slopeScale, ParameterScale::Logarithmic},
        {1e-3 * sketch.valueScale, 1e3 * sketch.valueScale, ParameterScale::Logarithmic}};
    std::vector<Eigen::VectorXd> starts;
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
            starts.push_back(Eigen::Vector2d(1.0 / intercept, 1.0 / slope));
        }
    }
    const double level = std::max(sketch.tailMean, 0.5 * peak);
    for (double k : {1.0, 3.0}) {
        for (double m : {1.0, 1.5})
            starts.push_back(Eigen::Vector2d(k * slopeGuess, m * level));
    }
    const auto solution = detail::fitBoundedLeastSquares(hyperbolaFunctions(), sketch.strain,
                                                         sketch.value, ranges, starts);
    Fitted fitted;
    if (solution.found) fitted.model = hyperbolaFrom(solution.parameters);
    fitted.quality = qualityOf(fitted.model, sketch, kHyperbolaParameters, solution);
    return fitted;
}

Fitted fitSoftening(const detail::CurveSketch& sketch, double slopeScale, double slopeGuess,
                    double peak, double strainAtPeak) {
    const double strainMax = sketch.strainMax;
    const std::vector<ParameterRange> ranges = {
        {1e-4 * slopeScale, 1e4 * slopeScale, ParameterScale::Logarithmic},
        {1e-3 * sketch.valueScale, 1e3 * sketch.valueScale, ParameterScale::Logarithmic},
        {1e-8 * slopeScale, 1e4 * slopeScale, ParameterScale::Logarithmic},
        {1.0, 30.0, ParameterScale::Logarithmic},
        {std::max(1e-3 * strainMax, sketch.resolvableStrain), 10.0 * strainMax,
         ParameterScale::Logarithmic}};
    const double residual = sketch.tailMean > 0.0 ? sketch.tailMean : 0.5 * peak;
    const double pulsePeakStrain = std::max(strainAtPeak, 0.02 * strainMax);
    std::vector<Eigen::VectorXd> starts;
    for (double k : {1.0, 3.0}) {
        for (double share : {0.25, 0.6}) {
            for (double a : {1.0, 2.0, 4.0, 10.0}) {
                for (double shift : {0.6, 1.2}) {
                    const double modulus = share * k * slopeGuess;
                    const double b = shift * pulsePeakStrain * std::pow(a, 1.0 / a);
                    const double c = std::max(softeningAmplitude(sketch, modulus, residual, a, b),
                                              1e-3 * slopeGuess);
                    Eigen::VectorXd start(kSofteningParameters);
                    start << modulus, residual, c, a, b;
                    starts.push_back(start);
                }
            }
        }
    }
    const auto solution = detail::fitBoundedLeastSquares(softeningFunctions(), sketch.strain,
                                                         sketch.value, ranges, starts);
    Fitted fitted;
    if (solution.found) fitted.model = softeningFrom(solution.parameters);
    fitted.quality = qualityOf(fitted.model, sketch, kSofteningParameters, solution);
    return fitted;
}

/// One fit of both models to the data as given (validated by the caller).
DeviatorFit fitOnce(std::span<const double> axialStrain, std::span<const double> deviatorPa) {
    const detail::CurveSketch sketch = detail::sketchCurve(axialStrain, deviatorPa);
    detail::requirePositive("the largest axialStrain", sketch.strainMax);

    DeviatorFit fit;
    const auto rawPeak = std::max_element(sketch.value.begin(), sketch.value.end());
    fit.rawPeakDeviatorPa = *rawPeak;
    fit.rawStrainAtPeak = sketch.strain[static_cast<std::size_t>(rawPeak - sketch.value.begin())];

    const double peak = sketch.smoothed[sketch.maximumIndex];
    if (!(peak > 0.0)) {
        fit.quality.pointCount = sketch.strain.size();
        fit.quality.message = "the deviator never becomes positive: nothing to fit";
        fit.hyperbolaQuality = fit.softeningQuality = fit.quality;
        return fit;
    }
    const double strainAtPeak = sketch.strain[sketch.maximumIndex];
    const double slopeScale = sketch.valueScale / sketch.strainMax;
    double slopeGuess = detail::initialSlope(sketch, sketch.maximumIndex, 0.5, 2);
    if (!(slopeGuess > 0.0)) slopeGuess = peak / std::max(strainAtPeak, 1e-3 * sketch.strainMax);

    const Fitted hyperbola = fitHyperbola(sketch, slopeScale, slopeGuess, peak);
    const Fitted softening = fitSoftening(sketch, slopeScale, slopeGuess, peak, strainAtPeak);
    fit.hyperbola = hyperbola.model;
    fit.hyperbolaQuality = hyperbola.quality;
    fit.softening = softening.model;
    fit.softeningQuality = softening.quality;
    const bool useSoftening = richerModelIsJustified(hyperbola.quality, softening.quality,
                                                     kSofteningParameters - kHyperbolaParameters);
    fit.choice = useSoftening ? DeviatorModelChoice::Softening : DeviatorModelChoice::Hyperbola;
    const Fitted& chosen = useSoftening ? softening : hyperbola;
    fit.model = chosen.model;
    fit.quality = chosen.quality;
    if (fit.quality.ok) fit.features = describeDeviatorCurve(fit.model, sketch.strainMax);
    return fit;
}

}  // namespace

DeviatorCurveFeatures describeDeviatorCurve(const DeviatorModel& model, double maximumStrain) {
    detail::requirePositive("maximumStrain", maximumStrain);
    const auto q = [&model](double e) { return model.deviatorPa(e); };
    DeviatorCurveFeatures features;
    features.initialTangentModulusPa = model.initialTangentModulusPa();
    const detail::Extremum peak = detail::maximumOnInterval(q, 0.0, maximumStrain);
    features.peakDeviatorPa = peak.value;
    features.strainAtPeak = peak.location;
    features.residualDeviatorPa = q(maximumStrain);
    features.softens = features.residualDeviatorPa < 0.995 * features.peakDeviatorPa;
    features.asymptoticResidualPa = model.residualStrengthPa;
    if (peak.value > 0.0 && peak.location > 0.0) {
        const double half = 0.5 * peak.value;
        features.strainAtHalfPeak = detail::firstUpCrossing(q, half, 0.0, peak.location);
        features.secantModulus50Pa = half / features.strainAtHalfPeak;
    }
    return features;
}

DeviatorFit fitDeviatorCurve(std::span<const double> axialStrain,
                             std::span<const double> deviatorPa) {
    detail::requireSameLength("axialStrain", axialStrain, "deviatorPa", deviatorPa);
    detail::requireAtLeast("axialStrain", axialStrain, kSofteningParameters + 1,
                           "to fit the five-parameter deviator model");
    detail::requireFinite("axialStrain", axialStrain);
    detail::requireFinite("deviatorPa", deviatorPa);
    const DeviatorFit first = fitOnce(axialStrain, deviatorPa);
    if (!first.softeningQuality.ok) return first;
    const std::vector<std::size_t> spikes = detail::findSpikes(
        axialStrain, deviatorPa, [&first](double e) { return first.softening.deviatorPa(e); });
    if (spikes.empty() || axialStrain.size() - spikes.size() < kSofteningParameters + 1) {
        return first;
    }
    const std::vector<double> strain = detail::without(axialStrain, spikes);
    if (!(*std::max_element(strain.begin(), strain.end()) > 0.0)) return first;
    DeviatorFit fit = fitOnce(strain, detail::without(deviatorPa, spikes));
    fit.excludedPoints = spikes;
    fit.rawPeakDeviatorPa = first.rawPeakDeviatorPa;
    fit.rawStrainAtPeak = first.rawStrainAtPeak;
    return fit;
}

}  // namespace graincal::optimizer

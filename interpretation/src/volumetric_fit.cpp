#include "graincal/interpretation/volumetric_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "curve_extrema.hpp"
#include "curve_sketch.hpp"
#include "curve_terms.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/dilatancy.hpp"
#include "least_squares.hpp"
#include "spikes.hpp"

namespace graincal::optimizer {

namespace {

using detail::ParameterRange;
using detail::ParameterScale;

constexpr std::size_t kHyperbolaParameters = 2;
constexpr std::size_t kTransientParameters = 5;

// The fitted parameters are magnitudes (|s|, |ε_res|, then h, g, f); `sign` is the branch.
VolumetricModel modelFrom(const Eigen::VectorXd& p, double sign) {
    VolumetricModel model;
    model.hyperbolicSlope = sign * p[0];
    model.residualVolumetricStrain = sign * p[1];
    if (p.size() == static_cast<Eigen::Index>(kTransientParameters)) {
        model.transientSlope = p[2];
        model.transientStrain = p[3];
        model.transientExponent = p[4];
    }
    return model;
}

detail::CurveModelFunctions hyperbolaFunctions(double sign) {
    return {[sign](double e, const Eigen::VectorXd& p) {
                return detail::hyperbola(e, sign * p[0], sign * p[1]);
            },
            [sign](double e, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> g) {
                detail::hyperbolaGradient(e, sign * p[0], sign * p[1], g[0], g[1]);
                g[0] *= sign;
                g[1] *= sign;
            }};
}

detail::CurveModelFunctions transientFunctions(double sign) {
    return {[sign](double e, const Eigen::VectorXd& p) {
                return detail::hyperbola(e, sign * p[0], sign * p[1]) +
                       p[2] * detail::pulseValue(e, p[3], p[4]);
            },
            [sign](double e, const Eigen::VectorXd& p, Eigen::Ref<Eigen::VectorXd> g) {
                detail::hyperbolaGradient(e, sign * p[0], sign * p[1], g[0], g[1]);
                g[0] *= sign;
                g[1] *= sign;
                const detail::PulseTerms pulse = detail::pulse(e, p[3], p[4]);
                g[2] = pulse.value;
                g[3] = p[2] * pulse.dStrainScale;
                g[4] = p[2] * pulse.dExponent;
            }};
}

/// Least-squares h on what the hyperbola leaves unexplained.
double transientAmplitude(const detail::CurveSketch& sketch, double slope, double residual,
                          double strainScale, double exponent) {
    double spp = 0.0;
    double spr = 0.0;
    for (std::size_t i = 0; i < sketch.strain.size(); ++i) {
        const double phi = detail::pulseValue(sketch.strain[i], strainScale, exponent);
        const double r = sketch.value[i] - detail::hyperbola(sketch.strain[i], slope, residual);
        spp += phi * phi;
        spr += phi * r;
    }
    return spp > 0.0 ? spr / spp : 0.0;
}

struct Fitted {
    VolumetricModel model;
    FitQuality quality;
};

Fitted assess(const detail::CurveSketch& sketch, const detail::LeastSquaresSolution& solution,
              double sign, std::size_t parameterCount) {
    Fitted fitted;
    fitted.quality.pointCount = sketch.strain.size();
    fitted.quality.parameterCount = parameterCount;
    if (!solution.found) {
        fitted.quality.message = "no starting point gave a finite fit";
        return fitted;
    }
    fitted.model = modelFrom(solution.parameters, sign);
    std::vector<double> predicted(sketch.strain.size());
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        predicted[i] = fitted.model.volumetricStrain(sketch.strain[i]);
    }
    fitted.quality = assessFit(sketch.value, predicted, parameterCount);
    if (fitted.quality.ok && !(fitted.quality.rSquared > 0.0)) {
        fitted.quality.ok = false;
        fitted.quality.message = std::isnan(fitted.quality.rSquared)
                                     ? "the data have no spread: R² is undefined"
                                     : "the model explains less than the mean of the data";
    } else if (fitted.quality.ok && !solution.converged) {
        fitted.quality.message = "Levenberg–Marquardt stopped on its evaluation budget";
    }
    return fitted;
}

struct DataFeatures {
    double initialSlope;
    double residual;
    /// Largest |ε_v|, and that over the largest strain: the scales the bounds are relative to.
    double scale;
    double slopeScale;
    double contractionStrain;
};

std::vector<ParameterRange> hyperbolaRanges(const DataFeatures& data) {
    return {{1e-4 * data.slopeScale, 1e3 * data.slopeScale, ParameterScale::Logarithmic},
            {1e-3 * data.scale, 1e3 * data.scale, ParameterScale::Logarithmic}};
}

Fitted fitBranch(const detail::CurveSketch& sketch, const DataFeatures& data, double sign,
                 bool withTransient) {
    const double strainMax = sketch.strainMax;
    std::vector<ParameterRange> ranges = hyperbolaRanges(data);
    const double residual = std::max(std::abs(data.residual), 0.05 * data.scale);
    std::vector<Eigen::VectorXd> starts;
    for (double residualFactor : {1.0, 1.5}) {
        for (double slope : {std::abs(data.initialSlope), 4.0 * residual / strainMax}) {
            const double s = std::clamp(slope, 2e-4 * data.slopeScale, 500.0 * data.slopeScale);
            const double r = residualFactor * residual;
            if (!withTransient) {
                starts.push_back(Eigen::Vector2d(s, r));
                continue;
            }
            for (double f : {1.0, 2.0, 4.0}) {
                for (double extremeStrain :
                     {data.contractionStrain, 0.05 * strainMax, 0.2 * strainMax}) {
                    if (!(extremeStrain > 0.0)) continue;
                    const double g = extremeStrain * std::pow(f, 1.0 / f);
                    const double h =
                        std::clamp(transientAmplitude(sketch, sign * s, sign * r, g, f),
                                   -990.0 * data.slopeScale, 990.0 * data.slopeScale);
                    Eigen::VectorXd start(kTransientParameters);
                    start << s, r, h, g, f;
                    starts.push_back(start);
                }
            }
        }
    }
    if (withTransient) {
        ranges.push_back({-1e3 * data.slopeScale, 1e3 * data.slopeScale, ParameterScale::Linear});
        ranges.push_back({std::max(1e-3 * strainMax, sketch.resolvableStrain), 10.0 * strainMax,
                          ParameterScale::Logarithmic});
        ranges.push_back({1.0, 30.0, ParameterScale::Logarithmic});
    }
    const auto functions = withTransient ? transientFunctions(sign) : hyperbolaFunctions(sign);
    const auto solution =
        detail::fitBoundedLeastSquares(functions, sketch.strain, sketch.value, ranges, starts);
    return assess(sketch, solution, sign,
                  withTransient ? kTransientParameters : kHyperbolaParameters);
}

/// Fits both sign branches and keeps the one with the smaller residual.
Fitted fitBothBranches(const detail::CurveSketch& sketch, const DataFeatures& data,
                       bool withTransient) {
    const Fitted contractive = fitBranch(sketch, data, 1.0, withTransient);
    const Fitted dilative = fitBranch(sketch, data, -1.0, withTransient);
    if (!dilative.quality.ok) return contractive;
    if (!contractive.quality.ok) return dilative;
    return dilative.quality.rootMeanSquareError < contractive.quality.rootMeanSquareError
               ? dilative
               : contractive;
}

/// One fit of both models to the data as given (validated by the caller).
VolumetricFit fitOnce(std::span<const double> axialStrain,
                      std::span<const double> volumetricStrain) {
    const detail::CurveSketch sketch = detail::sketchCurve(axialStrain, volumetricStrain);
    detail::requirePositive("the largest axialStrain", sketch.strainMax);

    VolumetricFit fit;
    if (!(sketch.valueScale > 0.0)) {
        fit.quality.pointCount = sketch.strain.size();
        fit.quality.message = "the volumetric strain is zero throughout: nothing to fit";
        fit.hyperbolaQuality = fit.transientQuality = fit.quality;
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

    const Fitted hyperbola = fitBothBranches(sketch, data, false);
    const Fitted transient = fitBothBranches(sketch, data, true);
    fit.hyperbola = hyperbola.model;
    fit.hyperbolaQuality = hyperbola.quality;
    fit.transient = transient.model;
    fit.transientQuality = transient.quality;
    const bool useTransient = richerModelIsJustified(hyperbola.quality, transient.quality,
                                                     kTransientParameters - kHyperbolaParameters);
    fit.choice = useTransient ? VolumetricModelChoice::Transient : VolumetricModelChoice::Hyperbola;
    const Fitted& chosen = useTransient ? transient : hyperbola;
    fit.model = chosen.model;
    fit.quality = chosen.quality;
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
        [&model](double e) { return model.volumetricStrain(e); }, 0.0, maximumStrain);
    features.maximumContraction = contraction.value;
    features.strainAtMaximumContraction = contraction.location;
    const detail::Extremum steepest = detail::minimumOnInterval(
        [&model](double e) { return model.slope(e); }, 0.0, maximumStrain);
    features.steepestDilativeSlope = steepest.value;
    features.strainAtSteepestDilation = steepest.location;
    features.dilatancyAngleDeg = dilatancyAngleDeg(steepest.value);
    features.dilates = steepest.value < 0.0;
    features.finalVolumetricStrain = model.volumetricStrain(maximumStrain);
    return features;
}

VolumetricFit fitVolumetricCurve(std::span<const double> axialStrain,
                                 std::span<const double> volumetricStrain) {
    detail::requireSameLength("axialStrain", axialStrain, "volumetricStrain", volumetricStrain);
    detail::requireAtLeast("axialStrain", axialStrain, kTransientParameters + 1,
                           "to fit the five-parameter volumetric model");
    detail::requireFinite("axialStrain", axialStrain);
    detail::requireFinite("volumetricStrain", volumetricStrain);
    const VolumetricFit first = fitOnce(axialStrain, volumetricStrain);
    if (!first.transientQuality.ok) return first;
    const std::vector<std::size_t> spikes =
        detail::findSpikes(axialStrain, volumetricStrain,
                           [&first](double e) { return first.transient.volumetricStrain(e); });
    if (spikes.empty() || axialStrain.size() - spikes.size() < kTransientParameters + 1) {
        return first;
    }
    const std::vector<double> strain = detail::without(axialStrain, spikes);
    if (!(*std::max_element(strain.begin(), strain.end()) > 0.0)) return first;
    VolumetricFit fit = fitOnce(strain, detail::without(volumetricStrain, spikes));
    fit.excludedPoints = spikes;
    return fit;
}

}  // namespace graincal::optimizer

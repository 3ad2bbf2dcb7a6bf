#pragma once
// The fit shared by the deviator and volumetric curves (hyperbola_pulse.hpp): bounded
// multi-start Levenberg–Marquardt of the hyperbola alone and with its pulse on each sign branch
// the curve allows, the parsimony rule between them, and one pass that leaves out spikes. What
// differs between the curves — the starting points, the bounds of the slopes, the branches — is
// theirs to say in a HyperbolaPulseProblem.

#include <algorithm>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "curve_sketch.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/hyperbola_pulse.hpp"
#include "least_squares.hpp"
#include "spikes.hpp"

namespace graincal::interpretation::detail {

inline constexpr std::size_t kHyperbolaParameters = 2;
inline constexpr std::size_t kHyperbolaPulseParameters = 5;

/// Where the pulse's strain scale and exponent sit in LM's parameter vector. LM's rounding
/// follows the order of its parameters and the interpretation fingerprint pins each curve's
/// order as it has always been; one order for both waits for an interpretation version bump.
enum class PulseSlots { ExponentThenStrain, StrainThenExponent };

struct HyperbolaPulseProblem {
    /// Bounds of s and c; those of r, b and a follow from the data's scales alone.
    ParameterRange slope;
    ParameterRange amplitude;
    PulseSlots pulseSlots = PulseSlots::StrainThenExponent;
    /// s and r are fitted as magnitudes times each sign here, the better branch kept.
    std::vector<double> branchSigns = {1.0};
    /// Starting points on a branch, s and r as magnitudes.
    std::function<std::vector<HyperbolaPulse>(double sign)> hyperbolaStarts;
    std::function<std::vector<HyperbolaPulse>(double sign)> pulseStarts;
};

/// Fits both candidates to the sketched data and keeps one by the parsimony rule.
HyperbolaPulseFit fitHyperbolaPulse(const CurveSketch& sketch,
                                    const HyperbolaPulseProblem& problem);

/// The fit of data with nothing to fit, saying why.
HyperbolaPulseFit nothingToFit(const CurveSketch& sketch, const std::string& why);

/// Least-squares pulse amplitude c on what the hyperbola (s, r) leaves unexplained.
double pulseAmplitudeOnRemainder(const CurveSketch& sketch, double slope, double asymptote,
                                 double pulseStrain, double pulseExponent);

/// Checks the arrays a curve fit is given; `valueName` names the second one, `curve` the model.
void requireFittableCurve(std::span<const double> axialStrain, const char* valueName,
                          std::span<const double> values, const char* curve);

/// Fits `sketched` (the data's sketch) with `fitSketch`, then once more without the spikes off
/// the model with the pulse, when there are any and enough points remain.
template <class Fit, class FitSketch>
Fit fitLeavingOutSpikes(std::span<const double> axialStrain, std::span<const double> values,
                        const CurveSketch& sketched, FitSketch fitSketch) {
    requirePositive("the largest axialStrain", sketched.strainMax);
    Fit first = fitSketch(sketched);
    if (!first.withPulseQuality.ok) return first;
    const std::vector<std::size_t> spikes =
        findSpikes(axialStrain, values, [&first](double e) { return first.withPulse.value(e); });
    if (spikes.empty() || axialStrain.size() - spikes.size() < kHyperbolaPulseParameters + 1) {
        return first;
    }
    const std::vector<double> strain = without(axialStrain, spikes);
    if (!(*std::max_element(strain.begin(), strain.end()) > 0.0)) return first;
    Fit fit = fitSketch(sketchCurve(strain, without(values, spikes)));
    fit.excludedPoints = spikes;
    return fit;
}

}  // namespace graincal::interpretation::detail

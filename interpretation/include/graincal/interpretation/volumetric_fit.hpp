#pragma once
// Fitting the study's volumetric model (eq. 4.11) to ε_v(ε_a) from a biaxial or triaxial test
// (compression positive), and reading Poisson's ratio and the dilatancy angle from the fitted
// curve.
//
// The model is the hyperbola-plus-pulse of hyperbola_pulse.hpp, the same construction as the
// deviator's, with a transient pulse:
//
//     ε_v(ε) = ε / (1/s + ε/ε_res)  +  h · ε · exp(−(ε/g)^f).
//
// Sign convention: compression positive (ε_v > 0 is a loss of volume, or of area in plane
// strain). The hyperbola starts with slope s and tends to r = ε_res, the volume at which the
// sample shears without further change (critical state): a loose, contractive sample has
// s > 0, ε_res > 0; a dense, dilative one s < 0, ε_res < 0 ("the slope term changes sign",
// study §4.2). The transient pulse (slope h at the origin, extreme at ε = g · f^(−1/f)) shapes
// the start: with h < 0 the dense sample dilates from the first increment, as the study's
// low-confinement plane-strain curves do (and then ν > 0.5); with h > |s| it first contracts
// and then dilates, the textbook dense-sand curve. The study asks |h| ≥ |1 − 2ν_i|
// (eq. 4.12–4.13); that is a statement about the sign of the initial slope, so the fit does not
// impose it and reports the initial slope s + h instead.
//
// The initial slope's elastic reading depends on the test:
//     triaxial (ε_v = ε_1 + 2ε_3, dε_3/dε_1 = −ν):               s + h = 1 − 2ν
//     plane strain (ε_v = ε_1 + ε_3, dε_3/dε_1 = −ν/(1 − ν)):    s + h = (1 − 2ν)/(1 − ν)
// The study writes the hyperbola's slope as 1 − 2ν_i, its 3D form (eq. 4.22).
//
// How: as for the deviator (deviator_fit.hpp), the hyperbola alone (h = 0) and the full model
// are fitted by bounded multi-start Levenberg–Marquardt and the full model is reported only when
// the parsimony rule of fit_quality.hpp accepts its three extra parameters. Because s and ε_res
// share a sign that the data must decide, every fit is run on both branches (contractive s,
// ε_res > 0 and dilative s, ε_res < 0) and the better kept. Starting points: the secant slope of
// the first points, the mean of the last fifth of the curve as ε_res, the transient term's
// extreme placed at the data's largest contraction (or early in the test when there is none)
// for f ∈ {1, 2, 4}, with h solved linearly. Bounds, relative to the data's slope scale
// S = max|ε_v| / ε_max: |s| ∈ [10⁻⁴, 10³] S, |h| ≤ 10³ S, |ε_res| within [10⁻³, 10³] × max|ε_v|,
// f ∈ [1, 30] and g ≥ two strain spacings (below, both would let the transient term fit the
// first one or two records and invent the initial slope: f < 1 puts a cusp at the origin),
// g ≤ 10 ε_max. Spikes are left out as for the deviator (one pass, six robust standard
// deviations off the full model).

#include <cstddef>
#include <span>
#include <vector>

#include "graincal/interpretation/hyperbola_pulse.hpp"

namespace graincal::interpretation {

using VolumetricModel = HyperbolaPulse;

enum class VolumetricModelChoice { Hyperbola, Transient };

/// ν from the initial slope of ε_v(ε_1) in a triaxial test: slope = 1 − 2ν.
double poissonRatioFromTriaxialSlope(double initialSlope);

/// ν from the initial slope of ε_v(ε_1) in plane strain: slope = (1 − 2ν)/(1 − ν), so
/// ν = (1 − slope)/(2 − slope).
double poissonRatioFromPlaneStrainSlope(double initialSlope);

struct VolumetricCurveFeatures {
    /// dε_v/dε at ε = 0 (s + h) and the Poisson's ratio it means in each test geometry.
    double initialSlope = 0.0;
    double poissonTriaxial = 0.0;
    double poissonPlaneStrain = 0.0;
    /// Largest ε_v of the fitted curve over [0, ε_max] (the most contracted state) and where.
    double maximumContraction = 0.0;
    double strainAtMaximumContraction = 0.0;
    /// The smallest (most dilative) slope dε_v/dε_1 of the fitted curve over [0, ε_max], where
    /// it occurs, and the dilatancy angle it gives (dilatancy.hpp); negative when the curve
    /// contracts throughout.
    double steepestDilativeSlope = 0.0;
    double strainAtSteepestDilation = 0.0;
    double dilatancyAngleDeg = 0.0;
    bool dilates = false;
    /// ε_v of the fitted curve at the largest tested strain.
    double finalVolumetricStrain = 0.0;
};

/// Reads the features of a volumetric model over [0, maximumStrain].
VolumetricCurveFeatures describeVolumetricCurve(const VolumetricModel& model, double maximumStrain);

/// The fit (its transient candidate is `withPulse`) and the features read from the kept model.
struct VolumetricFit : HyperbolaPulseFit {
    VolumetricCurveFeatures features;

    VolumetricModelChoice choice() const {
        return pulseKept ? VolumetricModelChoice::Transient : VolumetricModelChoice::Hyperbola;
    }
};

/// Fits ε_v(ε) to (axialStrain, volumetricStrain) pairs, compression positive. Throws
/// std::invalid_argument when the arrays differ in length, hold fewer than six points, are not
/// finite, or no strain is positive.
VolumetricFit fitVolumetricCurve(std::span<const double> axialStrain,
                                 std::span<const double> volumetricStrain);

}  // namespace graincal::interpretation

#pragma once
// Fitting the study's deviator model (eq. 4.10) to a biaxial or triaxial curve q(ε_a), and
// reading from the fitted curve what a soil laboratory reports.
//
// The model is the hyperbola-plus-pulse of hyperbola_pulse.hpp read as a Duncan–Chang hyperbola
// plus a softening term,
//
//     q(ε) = ε / (1/E_h + ε/σ_res)  +  c · ε · exp(−(ε/b)^a):
//
// s = E_h is the hyperbola's initial modulus (the study's E_i of eq. 4.8), r = σ_res the
// residual strength it tends to, and the pulse the softening (eq. 4.9): c its initial slope in
// Pa, a how brittle it is (larger a, sharper drop), b where it happens. The sum has a peak and
// softens to σ_res; its initial tangent modulus E_h + c is the study's "E_i" of eq. 4.10.
//
// Why fit at all: DEM curves are noisy (the study blames the loading rate), so peak, residual
// and slopes read point by point scatter; the study fitted eq. 4.10 for the same reason.
//
// How: both the pure hyperbola (c = 0, two parameters) and the full model (five) are fitted by
// bounded multi-start Levenberg–Marquardt. Starting points come from the data: the initial
// slope of the first points (up to half the peak), the smoothed peak and its strain, the mean
// of the last fifth of the curve as the residual level, and for the softening term a ladder of
// exponents a ∈ {1, 2, 4, 10} with b placed so that the term peaks near the data's peak and c
// solved linearly. Bounds, relative to the data's scales (largest q, largest strain, and the
// slope S = q_max / ε_max): E_h ∈ [10⁻⁴, 10⁴] S, c ∈ [10⁻⁸, 10⁴] S, σ_res ∈ [10⁻³, 10³] q_max,
// a ∈ [1, 30] (a < 1 puts a cusp at the origin, making E_h + c an artefact of the first
// record), b from two strain spacings (narrower would fit one or two records' noise) to
// 10 ε_max. The full model is reported only when the parsimony rule of
// fit_quality.hpp (Schwarz's criterion) says its extra three parameters pay for themselves.
//
// Spikes: one rejection pass leaves out points more than six robust standard deviations off the
// full model (a particle shooting off a wall) and fits again; they are listed in excludedPoints.
//
// Peak, residual and E50 are read from the fitted curve over the tested strain range, never
// extrapolated; the raw peak of the data is reported beside them.

#include <cstddef>
#include <span>
#include <vector>

#include "graincal/interpretation/hyperbola_pulse.hpp"

namespace graincal::interpretation {

using DeviatorModel = HyperbolaPulse;

enum class DeviatorModelChoice { Hyperbola, Softening };

/// What a laboratory reads from a deviator curve, here from a fitted model.
struct DeviatorCurveFeatures {
    /// dq/dε at ε = 0 (E_h + c).
    double initialTangentModulusPa = 0.0;
    /// Largest q of the fitted curve over [0, ε_max] and the strain where it occurs; for a
    /// curve that never softens that is the end of the test.
    double peakDeviatorPa = 0.0;
    double strainAtPeak = 0.0;
    /// The fitted curve ends more than 0.5 % below its peak.
    bool softens = false;
    /// q of the fitted curve at the largest tested strain.
    double residualDeviatorPa = 0.0;
    /// σ_res, the model's asymptote (where the curve would go with unlimited strain).
    double asymptoticResidualPa = 0.0;
    /// Secant modulus E50 = (q_peak / 2) / ε_50 on the rising branch of the fitted curve, and
    /// the strain ε_50 where q first reaches half the peak.
    double secantModulus50Pa = 0.0;
    double strainAtHalfPeak = 0.0;
};

/// Reads the features of a deviator model over the strain range [0, maximumStrain].
DeviatorCurveFeatures describeDeviatorCurve(const DeviatorModel& model, double maximumStrain);

/// The fit (its softening candidate is `withPulse`) and the features read from the kept model.
struct DeviatorFit : HyperbolaPulseFit {
    DeviatorCurveFeatures features;
    /// Largest measured q and its strain, without any model (spikes included).
    double rawPeakDeviatorPa = 0.0;
    double rawStrainAtPeak = 0.0;

    DeviatorModelChoice choice() const {
        return pulseKept ? DeviatorModelChoice::Softening : DeviatorModelChoice::Hyperbola;
    }
};

/// Fits q(ε) to (axialStrain, deviatorPa) pairs. Throws std::invalid_argument when the arrays
/// differ in length, hold fewer than six points (five parameters plus one), are not finite, or
/// no strain is positive. Ugly data never throws: a failed fit has quality.ok = false and a
/// message.
DeviatorFit fitDeviatorCurve(std::span<const double> axialStrain,
                             std::span<const double> deviatorPa);

}  // namespace graincal::interpretation

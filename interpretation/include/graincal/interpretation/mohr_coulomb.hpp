#pragma once
// Mohr–Coulomb failure envelope from several tests at different confining stresses.
//
// In the s–t plane, s = (σ1 + σ3)/2 (centre of the Mohr circle), t = (σ1 − σ3)/2 (its radius),
// the circles tangent to τ = c + σ tan φ have their tops on the Kf-line
//     t = c cos φ + s sin φ,
// so a least-squares line of t on s gives sin φ = slope and c = intercept / cos φ. Regressing
// the circles' tops is linear (fitting the tangent line to circles directly is not) and is the
// usual laboratory practice (the p–q diagram and its K_f-line of Lambe & Whitman, Soil
// Mechanics, 1969); the study (§4.2) found c ≈ 0.5 kPa this way and took it as zero.
//
// With one test there is no envelope: φ is the mobilised friction with c = 0 (and the result
// says so). Optionally the line is forced through the origin (c = 0), the study's choice for a
// cohesionless packing.

#include <span>

#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::interpretation {

struct MohrCoulombOptions {
    /// Fit t = s sin φ only (c = 0).
    bool throughOrigin = false;
};

struct MohrCoulombEnvelope {
    double frictionAngleDeg = 0.0;
    double cohesionPa = 0.0;
    /// Only one test was given: φ is its mobilised friction and c = 0 by assumption.
    bool fromSingleTest = false;
    /// c = 0 was imposed (single test or throughOrigin), not measured.
    bool cohesionAssumedZero = false;
    /// R² of the t–s regression (NaN for a single test); ok = false when the slope is not a sine
    /// of an angle between 0 and 90°.
    FitQuality quality;
};

/// Envelope from the (σ3, σ1) pairs of the tests (at peak, or at residual). Throws
/// std::invalid_argument when the arrays differ in length or are empty, or a σ3 is not
/// positive, or a σ1 is below its σ3.
MohrCoulombEnvelope fitMohrCoulomb(std::span<const double> sigma3Pa,
                                   std::span<const double> sigma1Pa,
                                   const MohrCoulombOptions& options = {});

}  // namespace graincal::interpretation

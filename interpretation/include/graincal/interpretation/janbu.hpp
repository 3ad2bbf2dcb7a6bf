#pragma once
// Janbu's law for the stress dependence of a soil modulus (Janbu 1963; study eq. 4.5):
//     E / p_a = K · (σ / p_a)^n,
// K the modulus number and n the stress exponent (both dimensionless), p_a the atmospheric
// pressure. The study uses it for the initial tangent modulus E_i against the confining stress
// of a biaxial series, and for the oedometric modulus E_oed against the vertical stress along
// one oedometer curve.
//
// The fit is the linear regression of ln(E/p_a) on ln(σ/p_a): slope n, intercept ln K. That is
// the law's own straight line, weights every decade of stress alike (a least-squares fit in
// linear space would let the stiffest, highest-stress point decide n), and needs no starting
// guess. R² is reported in log space (what was fitted) and in linear space (how well E itself
// is predicted). Janbu, N. (1963), Soil compressibility as determined by oedometer and triaxial
// tests, Proc. European Conf. SMFE, Wiesbaden, 1, 19–25.

#include <cstddef>
#include <limits>
#include <span>

#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::interpretation {

/// Standard atmosphere, the p_a of Janbu's law unless a call says otherwise.
inline constexpr double kAtmosphericPressurePa = 101325.0;

struct JanbuFit {
    /// K.
    double modulusNumber = 0.0;
    /// n.
    double stressExponent = 0.0;
    double atmosphericPressurePa = kAtmosphericPressurePa;
    /// Quality of the log–log regression (R² of ln E).
    FitQuality quality;
    /// R² of E itself against K p_a (σ/p_a)^n.
    double rSquaredLinear = std::numeric_limits<double>::quiet_NaN();

    /// E(σ) = K p_a (σ/p_a)^n.
    double modulusPa(double stressPa) const;
};

/// Fits K and n. Throws std::invalid_argument when the arrays differ in length, hold fewer than
/// two points, or any stress, modulus or p_a is not positive.
JanbuFit fitJanbu(std::span<const double> stressPa, std::span<const double> modulusPa,
                  double atmosphericPressurePa = kAtmosphericPressurePa);

}  // namespace graincal::interpretation

#pragma once
// The study's model of both shear curves (eq. 4.10 for the deviator, eq. 4.11 for the
// volumetric strain): a hyperbola plus a pulse that starts at the origin and dies out,
//
//     y(ε) = ε / (1/s + ε/r)  +  c · ε · exp(−(|ε|/b)^a)
//            └ Duncan & Chang (1970) ┘  └──── pulse ────┘
//
// The hyperbola passes through the origin with slope s and tends to its asymptote r (s and r
// share their sign, otherwise the denominator vanishes at ε = −r/s and the curve has a pole).
// The pulse also starts at the origin, with slope c, reaches its extreme at ε = b · a^(−1/a)
// (value c · b · a^(−1/a) · e^(−1/a); the study prints "b/a", which agrees only for a = 1) and
// decays to zero: a sets how sharp it is, b where it happens, c how large it is. c = 0 is the
// hyperbola alone. The initial slope of the whole curve is s + c. For ε < 0 (noise around the
// start) the pulse uses |ε| in the power, which keeps the curve defined and odd about the
// origin. What each parameter means on each curve is in deviator_fit.hpp and volumetric_fit.hpp.
//
// References: Albuquerque, B. C. P. (2016), MSc dissertation, Universidade de Brasília (the
// study in shared/seed), eq. 4.8–4.11; Duncan, J. M. & Chang, C.-Y. (1970), Nonlinear analysis
// of stress and strain in soils, J. Soil Mech. Found. Div. ASCE 96, 1629–1653.

#include <cstddef>
#include <vector>

#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::interpretation {

struct HyperbolaPulse {
    /// s, the hyperbola's initial slope.
    double hyperbolaSlope = 0.0;
    /// r, the hyperbola's asymptote, same sign as s.
    double hyperbolaAsymptote = 0.0;
    /// c, the pulse's initial slope; 0 for the hyperbola alone.
    double pulseAmplitude = 0.0;
    /// b > 0, the pulse's strain scale.
    double pulseStrain = 1.0;
    /// a > 0, the pulse's sharpness.
    double pulseExponent = 1.0;

    /// y(ε).
    double value(double strain) const;

    /// dy/dε.
    double slope(double strain) const;

    /// dy/dε at ε = 0: s + c.
    double initialSlope() const { return hyperbolaSlope + pulseAmplitude; }
};

/// Both candidates fitted to one curve — the hyperbola alone and with its pulse — and the one
/// the parsimony rule of fit_quality.hpp keeps.
struct HyperbolaPulseFit {
    /// The pulse's three extra parameters paid for themselves.
    bool pulseKept = false;
    HyperbolaPulse model;
    FitQuality quality;
    HyperbolaPulse hyperbola;
    FitQuality hyperbolaQuality;
    HyperbolaPulse withPulse;
    FitQuality withPulseQuality;
    /// Input indices of the spikes left out of the fit (spikes.hpp); the qualities count only
    /// the points that were fitted.
    std::vector<std::size_t> excludedPoints;
};

}  // namespace graincal::interpretation

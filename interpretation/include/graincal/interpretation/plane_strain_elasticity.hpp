#pragma once
// Isotropic elasticity read from plane-strain (biaxial) and oedometer slopes, so that E and ν
// are reported as a soil engineer means them (study eq. 2.40–2.42 and 4.19–4.22, SPEC §2).
// With ε_z = 0 and a constant confining stress (dσ_x = 0), axis y loaded:
//     E_biax = dσ_y/dε_y = E / (1 − ν²)                    (4.20, the plane-strain modulus)
//     dε_x/dε_y = −ν / (1 − ν)                             (4.22, the lateral strain ratio)
// and in the oedometer (ε_x = ε_z = 0):
//     E_oed = dσ_y/dε_y = E (1 − ν) / ((1 + ν)(1 − 2ν))   (4.19, the constrained modulus)
// so that E_biax / E_oed = (1 − 2ν)/(1 − ν)² (4.21). Inverting:
//   - from the two biaxial slopes: ν = −r/(1 − r) with r = dε_x/dε_y, then E = E_biax (1 − ν²);
//   - from E_biax and E_oed: with u = 1 − ν the ratio R = E_biax/E_oed gives R u² − 2u + 1 = 0,
//     u = (1 − √(1 − R))/R = 1/(1 + √(1 − R)). R cannot exceed 1 (its maximum, at ν = 0); the root
//     with ν ≥ 0 is returned (for 0.75 < R < 1 a second root ν < 0 also exists, not physical for a
//     sand).
// The study found the two estimates of ν disagree (its eq. 4.23: ν_measured ≈ 0.9 ν_calculated)
// and doubted that a single layer of spheres is in plane strain at all: report both.

#include <limits>
#include <string>

namespace graincal::interpretation {

struct SoilElasticity {
    /// E, the soil's Young's modulus.
    double youngModulusPa = std::numeric_limits<double>::quiet_NaN();
    /// ν, the soil's Poisson's ratio.
    double poissonRatio = std::numeric_limits<double>::quiet_NaN();
    /// E_biax = E/(1 − ν²), the slope dσ_y/dε_y of a plane-strain test.
    double planeStrainModulusPa = std::numeric_limits<double>::quiet_NaN();
    /// E_oed = E(1 − ν)/((1 + ν)(1 − 2ν)), the constrained (oedometric) modulus.
    double oedometricModulusPa = std::numeric_limits<double>::quiet_NaN();
    /// dε_x/dε_y = −ν/(1 − ν) in plane strain.
    double lateralStrainRatio = std::numeric_limits<double>::quiet_NaN();
    /// false when the slopes admit no isotropic elastic solid (e.g. E_biax > E_oed, or a
    /// lateral ratio that gives ν ≥ 0.5); `message` says which.
    bool ok = false;
    std::string message;
};

/// Everything from E and ν. Throws std::invalid_argument unless E > 0 and −1 < ν < 0.5.
SoilElasticity elasticityFromYoungAndPoisson(double youngModulusPa, double poissonRatio);

/// E and ν from the biaxial test's slopes E_biax = dσ_y/dε_y and r = dε_x/dε_y (negative when the
/// sample bulges). Throws std::invalid_argument unless E_biax > 0 and r is finite.
SoilElasticity elasticityFromBiaxialSlopes(double planeStrainModulusPa, double lateralStrainRatio);

/// ν from E_biax/E_oed (eq. 4.21), then E. Throws std::invalid_argument unless both moduli are
/// positive.
SoilElasticity elasticityFromModulusRatio(double planeStrainModulusPa, double oedometricModulusPa);

}  // namespace graincal::interpretation

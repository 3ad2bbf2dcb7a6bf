#pragma once
// The elasticity of an unload–reload loop in a shear test: E_ur and ν_ur, the parameters of
// PLAXIS's Hardening Soil model (Schanz, Vermeer & Bonnier 1999). The loop starts unloading at
// its top A, turns at its bottom B and is reloaded to q_A at C. Its chord, from B to the mean of
// A and C (the top of the loop before and after it, which differ by the loop's small ratchet),
// gives the slopes
//     M = Δq / Δε1,   s = Δε_v / Δε1     (Δ: top minus bottom)
// and the soil's elasticity as for the initial slopes: in plane strain M = E/(1 − ν²) and
// s = (1 − 2ν)/(1 − ν), so ν = (1 − s)/(2 − s), E = M (1 − ν²); in a triaxial test M = E and
// s = 1 − 2ν. Using both branches averages the hysteresis of unloading and reloading out.

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace graincal::optimizer {

struct UnloadReloadElasticity {
    bool ok = false;
    std::string message;                                                ///< why not ok
    double loadingSlopePa = std::numeric_limits<double>::quiet_NaN();   ///< M
    double volumetricSlope = std::numeric_limits<double>::quiet_NaN();  ///< s
    double poissonRatio = std::numeric_limits<double>::quiet_NaN();     ///< ν_ur
    double youngModulusPa = std::numeric_limits<double>::quiet_NaN();   ///< E_ur
};

/// The loop's points in order, A first, C last, B at `bottom`. Throws std::invalid_argument when
/// the arrays differ in length, hold fewer than three points or `bottom` is not inside them. A
/// loop that does not close upward (Δε1 ≤ 0, Δq ≤ 0) or gives ν outside (−1, 0.5) is not ok.
UnloadReloadElasticity unloadReloadElasticity(std::span<const double> axialStrain,
                                              std::span<const double> volumetricStrain,
                                              std::span<const double> deviatorPa,
                                              std::size_t bottom, bool planeStrain);

}  // namespace graincal::optimizer

#pragma once
// The elasticity of an unload–reload loop in a shear test: E_ur and ν_ur, the parameters of
// PLAXIS's Hardening Soil model (Schanz, Vermeer & Bonnier 1999). The loop starts unloading at
// its top A, turns at its bottom B and is reloaded to q_A at C.
//
// They are read on the elastic part of the loop: the first half of the unloading branch, from A
// until q has fallen by half of q_A − q_B. Plastic flow stops as soon as q falls from the yield
// surface, and the grains start to slide back only towards B; the reloading branch, instead,
// meets the yield surface again before C, so that a dense sample that still dilates at A dilates
// again on it and a chord from B to C reads that dilation as elasticity (ν_ur > 0.5 on dense
// rough samples). Over those points, least-squares slopes
//     M = dq / dε1,   s = dε_v / dε1
// give the soil's elasticity as for the initial slopes: in plane strain M = E/(1 − ν²) and
// s = (1 − 2ν)/(1 − ν), so ν = (1 − s)/(2 − s), E = M (1 − ν²); in a triaxial test M = E and
// s = 1 − 2ν. The chord's slopes (B to the mean of A and C) are reported beside them.

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace graincal::interpretation {

struct UnloadReloadElasticity {
    bool ok = false;
    std::string message;                                                ///< why not ok
    double loadingSlopePa = std::numeric_limits<double>::quiet_NaN();   ///< M
    double volumetricSlope = std::numeric_limits<double>::quiet_NaN();  ///< s
    double poissonRatio = std::numeric_limits<double>::quiet_NaN();     ///< ν_ur
    double youngModulusPa = std::numeric_limits<double>::quiet_NaN();   ///< E_ur
    std::size_t points = 0;  ///< on the unloading branch's first half, A included
    double chordSlopePa = std::numeric_limits<double>::quiet_NaN();  ///< B to mean(A, C)
    double chordVolumetricSlope = std::numeric_limits<double>::quiet_NaN();
};

/// The loop's points in order, A first, C last, B at `bottom`. Throws std::invalid_argument when
/// the arrays differ in length, hold fewer than three points or `bottom` is not inside them. A
/// loop whose unloading does not fall in both ε1 and q, or gives ν outside (−1, 0.5), is not ok;
/// fewer than three points on the unloading's first half: the slopes come from A to the first
/// point past it (the chord of that part).
UnloadReloadElasticity unloadReloadElasticity(std::span<const double> axialStrain,
                                              std::span<const double> volumetricStrain,
                                              std::span<const double> deviatorPa,
                                              std::size_t bottom, bool planeStrain);

}  // namespace graincal::interpretation

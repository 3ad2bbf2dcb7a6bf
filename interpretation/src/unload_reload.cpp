#include "graincal/interpretation/unload_reload.hpp"

#include <stdexcept>

#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/linear_regression.hpp"
#include "graincal/interpretation/volumetric_fit.hpp"

namespace graincal::interpretation {

UnloadReloadElasticity unloadReloadElasticity(std::span<const double> axialStrain,
                                              std::span<const double> volumetricStrain,
                                              std::span<const double> deviatorPa,
                                              std::size_t bottom, bool planeStrain) {
    detail::requireSameLength("axialStrain", axialStrain, "volumetricStrain", volumetricStrain);
    detail::requireSameLength("axialStrain", axialStrain, "deviatorPa", deviatorPa);
    const std::size_t n = axialStrain.size();
    if (n < 3) throw std::invalid_argument("axialStrain: a loop needs three points at least");
    if (bottom == 0 || bottom + 1 >= n)
        throw std::invalid_argument("bottom = " + std::to_string(bottom) +
                                    " must lie strictly between the loop's first and last point");
    UnloadReloadElasticity out;
    auto top = [&](std::span<const double> v) { return 0.5 * (v[0] + v[n - 1]); };
    const double chordStrain = top(axialStrain) - axialStrain[bottom];
    if (chordStrain > 0) {
        out.chordSlopePa = (top(deviatorPa) - deviatorPa[bottom]) / chordStrain;
        out.chordVolumetricSlope = (top(volumetricStrain) - volumetricStrain[bottom]) / chordStrain;
    }
    // The unloading's first half: from its turning point A (the largest q before B: a reversal
    // eased over a few vibration periods still loads a little after the loop's first record)
    // down to q_A − (q_A − q_B) / 2.
    std::size_t turn = 0;
    for (std::size_t k = 1; k < bottom; ++k)
        if (deviatorPa[k] > deviatorPa[turn]) turn = k;
    const double half = deviatorPa[turn] - 0.5 * (deviatorPa[turn] - deviatorPa[bottom]);
    std::size_t last = turn;
    while (last + 1 <= bottom && deviatorPa[last + 1] >= half)
        ++last;
    last = std::max<std::size_t>(last, turn + 1);  // turn < bottom: A and the point after it
    const std::span<const double> e1 = axialStrain.subspan(turn, last - turn + 1);
    const std::span<const double> ev = volumetricStrain.subspan(turn, last - turn + 1);
    const std::span<const double> q = deviatorPa.subspan(turn, last - turn + 1);
    out.points = e1.size();
    if (!(e1.front() > e1.back()) || !(q.front() > q.back())) {
        out.message = "the loop's unloading does not fall in both axial strain and q";
        return out;
    }
    const LinearFit stiffness = fitLine(e1, q);
    const LinearFit volume = fitLine(e1, ev);
    out.loadingSlopePa = stiffness.slope;
    out.volumetricSlope = volume.slope;
    if (!(out.loadingSlopePa > 0)) {
        out.message = "the loop's unloading gives a non-positive slope dq/de1";
        return out;
    }
    const double nu = planeStrain ? poissonRatioFromPlaneStrainSlope(out.volumetricSlope)
                                  : poissonRatioFromTriaxialSlope(out.volumetricSlope);
    out.poissonRatio = nu;
    if (!(nu > -1.0 && nu < 0.5)) {
        out.message = "the unloading's volumetric slope " +
                      detail::formatNumber(out.volumetricSlope) +
                      " gives nu = " + detail::formatNumber(nu) + ", outside (-1, 0.5)";
        return out;
    }
    out.youngModulusPa = planeStrain ? out.loadingSlopePa * (1.0 - nu * nu) : out.loadingSlopePa;
    out.ok = true;
    return out;
}

}  // namespace graincal::interpretation

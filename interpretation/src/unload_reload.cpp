#include "graincal/interpretation/unload_reload.hpp"

#include <stdexcept>

#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/volumetric_fit.hpp"

namespace graincal::optimizer {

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
    auto top = [&](std::span<const double> v) { return 0.5 * (v[0] + v[n - 1]); };
    const double de1 = top(axialStrain) - axialStrain[bottom];
    const double dev = top(volumetricStrain) - volumetricStrain[bottom];
    const double dq = top(deviatorPa) - deviatorPa[bottom];
    UnloadReloadElasticity out;
    if (!(de1 > 0) || !(dq > 0)) {
        out.message = "the loop's top is not above its bottom in axial strain and q";
        return out;
    }
    out.loadingSlopePa = dq / de1;
    out.volumetricSlope = dev / de1;
    const double nu = planeStrain ? poissonRatioFromPlaneStrainSlope(out.volumetricSlope)
                                  : poissonRatioFromTriaxialSlope(out.volumetricSlope);
    out.poissonRatio = nu;
    if (!(nu > -1.0 && nu < 0.5)) {
        out.message = "the loop's volumetric slope " + detail::formatNumber(out.volumetricSlope) +
                      " gives nu = " + detail::formatNumber(nu) + ", outside (-1, 0.5)";
        return out;
    }
    out.youngModulusPa = planeStrain ? out.loadingSlopePa * (1.0 - nu * nu) : out.loadingSlopePa;
    out.ok = true;
    return out;
}

}  // namespace graincal::optimizer

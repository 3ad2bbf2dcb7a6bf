#include "graincal/interpretation/plane_strain_elasticity.hpp"

#include <cmath>
#include <stdexcept>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

namespace {

SoilElasticity fromYoungAndPoisson(double youngModulusPa, double poissonRatio) {
    SoilElasticity elasticity;
    const double nu = poissonRatio;
    elasticity.youngModulusPa = youngModulusPa;
    elasticity.poissonRatio = nu;
    elasticity.planeStrainModulusPa = youngModulusPa / (1.0 - nu * nu);
    elasticity.oedometricModulusPa = youngModulusPa * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu));
    elasticity.lateralStrainRatio = -nu / (1.0 - nu);
    elasticity.ok = true;
    return elasticity;
}

bool admissible(double poissonRatio) {
    return poissonRatio > -1.0 && poissonRatio < 0.5;
}

}  // namespace

SoilElasticity elasticityFromYoungAndPoisson(double youngModulusPa, double poissonRatio) {
    detail::requirePositive("youngModulusPa", youngModulusPa);
    if (!admissible(poissonRatio)) {
        throw std::invalid_argument("poissonRatio = " + detail::formatNumber(poissonRatio) +
                                    " must lie in (-1, 0.5)");
    }
    return fromYoungAndPoisson(youngModulusPa, poissonRatio);
}

SoilElasticity elasticityFromBiaxialSlopes(double planeStrainModulusPa, double lateralStrainRatio) {
    detail::requirePositive("planeStrainModulusPa", planeStrainModulusPa);
    if (!std::isfinite(lateralStrainRatio)) {
        throw std::invalid_argument("lateralStrainRatio is not a finite number");
    }
    const double nu = -lateralStrainRatio / (1.0 - lateralStrainRatio);
    if (!admissible(nu)) {
        SoilElasticity elasticity;
        elasticity.planeStrainModulusPa = planeStrainModulusPa;
        elasticity.lateralStrainRatio = lateralStrainRatio;
        elasticity.poissonRatio = nu;
        elasticity.message = "lateral strain ratio " + detail::formatNumber(lateralStrainRatio) +
                             " gives nu = " + detail::formatNumber(nu) +
                             ", outside (-1, 0.5): no isotropic elastic solid (dilation?)";
        return elasticity;
    }
    SoilElasticity elasticity = fromYoungAndPoisson(planeStrainModulusPa * (1.0 - nu * nu), nu);
    elasticity.planeStrainModulusPa = planeStrainModulusPa;
    elasticity.lateralStrainRatio = lateralStrainRatio;
    return elasticity;
}

SoilElasticity elasticityFromModulusRatio(double planeStrainModulusPa, double oedometricModulusPa) {
    detail::requirePositive("planeStrainModulusPa", planeStrainModulusPa);
    detail::requirePositive("oedometricModulusPa", oedometricModulusPa);
    const double ratio = planeStrainModulusPa / oedometricModulusPa;
    if (ratio > 1.0) {
        SoilElasticity elasticity;
        elasticity.planeStrainModulusPa = planeStrainModulusPa;
        elasticity.oedometricModulusPa = oedometricModulusPa;
        elasticity.message = "E_biax / E_oed = " + detail::formatNumber(ratio) +
                             " exceeds 1: no Poisson's ratio satisfies eq. 4.21";
        return elasticity;
    }
    // (1 − √(1 − R))/R rationalised, so that a small ratio does not cancel digits away.
    const double nu = 1.0 - 1.0 / (1.0 + std::sqrt(1.0 - ratio));
    SoilElasticity elasticity = fromYoungAndPoisson(planeStrainModulusPa * (1.0 - nu * nu), nu);
    elasticity.planeStrainModulusPa = planeStrainModulusPa;
    elasticity.oedometricModulusPa = oedometricModulusPa;
    return elasticity;
}

}  // namespace graincal::interpretation

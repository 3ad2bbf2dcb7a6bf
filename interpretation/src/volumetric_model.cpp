#include "graincal/interpretation/volumetric_model.hpp"

#include "curve_terms.hpp"

namespace graincal::optimizer {

double VolumetricModel::volumetricStrain(double axialStrain) const {
    return detail::hyperbola(axialStrain, hyperbolicSlope, residualVolumetricStrain) +
           transientSlope * detail::pulseValue(axialStrain, transientStrain, transientExponent);
}

double VolumetricModel::slope(double axialStrain) const {
    return detail::hyperbolaSlope(axialStrain, hyperbolicSlope, residualVolumetricStrain) +
           transientSlope * detail::pulseSlope(axialStrain, transientStrain, transientExponent);
}

}  // namespace graincal::optimizer

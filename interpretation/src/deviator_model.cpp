#include "graincal/interpretation/deviator_model.hpp"

#include "curve_terms.hpp"

namespace graincal::optimizer {

double DeviatorModel::deviatorPa(double axialStrain) const {
    return detail::hyperbola(axialStrain, hyperbolicModulusPa, residualStrengthPa) +
           softeningModulusPa * detail::pulseValue(axialStrain, softeningStrain, softeningExponent);
}

double DeviatorModel::tangentModulusPa(double axialStrain) const {
    return detail::hyperbolaSlope(axialStrain, hyperbolicModulusPa, residualStrengthPa) +
           softeningModulusPa * detail::pulseSlope(axialStrain, softeningStrain, softeningExponent);
}

}  // namespace graincal::optimizer

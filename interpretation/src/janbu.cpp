#include "graincal/interpretation/janbu.hpp"

#include <cmath>
#include <vector>

#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/linear_regression.hpp"

namespace graincal::interpretation {

double JanbuFit::modulusPa(double stressPa) const {
    return modulusNumber * atmosphericPressurePa *
           std::pow(stressPa / atmosphericPressurePa, stressExponent);
}

JanbuFit fitJanbu(std::span<const double> stressPa, std::span<const double> modulusPa,
                  double atmosphericPressurePa) {
    detail::requireSameLength("stressPa", stressPa, "modulusPa", modulusPa);
    detail::requireAtLeast("stressPa", stressPa, 2, "to fit K and n");
    detail::requirePositive("stressPa", stressPa);
    detail::requirePositive("modulusPa", modulusPa);
    detail::requirePositive("atmosphericPressurePa", atmosphericPressurePa);
    std::vector<double> logStress(stressPa.size());
    std::vector<double> logModulus(stressPa.size());
    for (std::size_t i = 0; i < stressPa.size(); ++i) {
        logStress[i] = std::log(stressPa[i] / atmosphericPressurePa);
        logModulus[i] = std::log(modulusPa[i] / atmosphericPressurePa);
    }
    const LinearFit line = fitLine(logStress, logModulus);
    JanbuFit fit;
    fit.atmosphericPressurePa = atmosphericPressurePa;
    fit.quality = line.quality;
    if (!line.quality.ok) return fit;
    fit.modulusNumber = std::exp(line.intercept);
    fit.stressExponent = line.slope;
    std::vector<double> predicted(stressPa.size());
    for (std::size_t i = 0; i < stressPa.size(); ++i)
        predicted[i] = fit.modulusPa(stressPa[i]);
    fit.rSquaredLinear = coefficientOfDetermination(modulusPa, predicted);
    return fit;
}

}  // namespace graincal::interpretation

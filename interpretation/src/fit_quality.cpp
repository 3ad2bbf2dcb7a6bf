#include "graincal/interpretation/fit_quality.hpp"

#include <algorithm>
#include <cmath>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

namespace {

double sumOfSquaredResiduals(std::span<const double> observed, std::span<const double> predicted) {
    double sum = 0.0;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        const double r = observed[i] - predicted[i];
        sum += r * r;
    }
    return sum;
}

double totalSumOfSquares(std::span<const double> observed) {
    double mean = 0.0;
    for (double y : observed)
        mean += y;
    mean /= static_cast<double>(observed.size());
    double sum = 0.0;
    for (double y : observed)
        sum += (y - mean) * (y - mean);
    return sum;
}

}  // namespace

double coefficientOfDetermination(std::span<const double> observed,
                                  std::span<const double> predicted) {
    detail::requireSameLength("observed", observed, "predicted", predicted);
    detail::requireAtLeast("observed", observed, 1, "to compute R²");
    const double sst = totalSumOfSquares(observed);
    if (!(sst > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return 1.0 - sumOfSquaredResiduals(observed, predicted) / sst;
}

FitQuality assessFit(std::span<const double> observed, std::span<const double> predicted,
                     std::size_t parameterCount) {
    detail::requireSameLength("observed", observed, "predicted", predicted);
    detail::requireAtLeast("observed", observed, 1, "to assess a fit");
    FitQuality quality;
    quality.pointCount = observed.size();
    quality.parameterCount = parameterCount;
    const double sse = sumOfSquaredResiduals(observed, predicted);
    quality.rootMeanSquareError = std::sqrt(sse / static_cast<double>(observed.size()));
    quality.rSquared = coefficientOfDetermination(observed, predicted);
    quality.ok = std::isfinite(sse);
    if (!quality.ok) quality.message = "the model's predictions are not finite";
    return quality;
}

bool richerModelIsJustified(const FitQuality& simple, const FitQuality& rich,
                            std::size_t extraParameters) {
    if (!rich.ok || !std::isfinite(rich.rSquared)) return false;
    if (!simple.ok || !std::isfinite(simple.rSquared)) return true;
    // A floor on the unexplained fraction keeps the logarithm finite for noiseless data: two
    // fits that are both exact to rounding are equally good, and then the simpler one wins.
    constexpr double floor = 1e-14;
    const double unexplainedSimple = std::max(1.0 - simple.rSquared, floor);
    const double unexplainedRich = std::max(1.0 - rich.rSquared, floor);
    const double n = static_cast<double>(rich.pointCount);
    const double criterion = n * std::log(unexplainedRich / unexplainedSimple) +
                             static_cast<double>(extraParameters) * std::log(n);
    return criterion < 0.0;
}

}  // namespace graincal::interpretation

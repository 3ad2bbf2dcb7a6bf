#include "graincal/interpretation/linear_regression.hpp"

#include <vector>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::optimizer {

namespace {

FitQuality qualityOfLine(std::span<const double> x, std::span<const double> y, double slope,
                         double intercept, std::size_t parameterCount) {
    std::vector<double> predicted(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        predicted[i] = intercept + slope * x[i];
    return assessFit(y, predicted, parameterCount);
}

}  // namespace

LinearFit fitLine(std::span<const double> x, std::span<const double> y) {
    detail::requireSameLength("x", x, "y", y);
    detail::requireAtLeast("x", x, 2, "to fit a line");
    detail::requireFinite("x", x);
    detail::requireFinite("y", y);
    const double n = static_cast<double>(x.size());
    double meanX = 0.0;
    double meanY = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        meanX += x[i];
        meanY += y[i];
    }
    meanX /= n;
    meanY /= n;
    // Centred sums avoid the cancellation of Σx² − n x̄² when x is log σ far from zero.
    double sxx = 0.0;
    double sxy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += (x[i] - meanX) * (x[i] - meanX);
        sxy += (x[i] - meanX) * (y[i] - meanY);
    }
    LinearFit fit;
    if (!(sxx > 0.0)) {
        fit.quality.pointCount = x.size();
        fit.quality.parameterCount = 2;
        fit.quality.message = "all x values are equal: the slope is undetermined";
        return fit;
    }
    fit.slope = sxy / sxx;
    fit.intercept = meanY - fit.slope * meanX;
    fit.quality = qualityOfLine(x, y, fit.slope, fit.intercept, 2);
    return fit;
}

LinearFit fitLineThroughOrigin(std::span<const double> x, std::span<const double> y) {
    detail::requireSameLength("x", x, "y", y);
    detail::requireAtLeast("x", x, 1, "to fit a line through the origin");
    detail::requireFinite("x", x);
    detail::requireFinite("y", y);
    double sxx = 0.0;
    double sxy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    LinearFit fit;
    if (!(sxx > 0.0)) {
        fit.quality.pointCount = x.size();
        fit.quality.parameterCount = 1;
        fit.quality.message = "all x values are zero: the slope is undetermined";
        return fit;
    }
    fit.slope = sxy / sxx;
    fit.quality = qualityOfLine(x, y, fit.slope, 0.0, 1);
    return fit;
}

}  // namespace graincal::optimizer

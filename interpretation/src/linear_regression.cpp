#include "graincal/interpretation/linear_regression.hpp"

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

namespace {

FitQuality qualityOfLine(std::span<const double> x, std::span<const double> y, double slope,
                         double intercept, std::size_t parameterCount) {
    std::vector<double> predicted(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        predicted[i] = intercept + slope * x[i];
    return assessFit(y, predicted, parameterCount);
}

void requireLinePoints(std::span<const double> x, std::span<const double> y, std::size_t minimum,
                       std::string_view purpose) {
    detail::requireSameLength("x", x, "y", y);
    detail::requireAtLeast("x", x, minimum, purpose);
    detail::requireFinite("x", x);
    detail::requireFinite("y", y);
}

LinearFit undeterminedSlope(std::size_t pointCount, std::size_t parameterCount,
                            std::string message) {
    LinearFit fit;
    fit.quality.pointCount = pointCount;
    fit.quality.parameterCount = parameterCount;
    fit.quality.message = std::move(message);
    return fit;
}

}  // namespace

LinearFit fitLine(std::span<const double> x, std::span<const double> y) {
    requireLinePoints(x, y, 2, "to fit a line");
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
    if (!(sxx > 0.0)) {
        return undeterminedSlope(x.size(), 2, "all x values are equal: the slope is undetermined");
    }
    LinearFit fit;
    fit.slope = sxy / sxx;
    fit.intercept = meanY - fit.slope * meanX;
    fit.quality = qualityOfLine(x, y, fit.slope, fit.intercept, 2);
    return fit;
}

LinearFit fitLineThroughOrigin(std::span<const double> x, std::span<const double> y) {
    requireLinePoints(x, y, 1, "to fit a line through the origin");
    double sxx = 0.0;
    double sxy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    if (!(sxx > 0.0)) {
        return undeterminedSlope(x.size(), 1, "all x values are zero: the slope is undetermined");
    }
    LinearFit fit;
    fit.slope = sxy / sxx;
    fit.quality = qualityOfLine(x, y, fit.slope, 0.0, 1);
    return fit;
}

}  // namespace graincal::interpretation

#pragma once
// Rough features of a measured curve, read straight from the data, that seed the nonlinear
// fits: where it peaks, where it ends up, how steeply it starts. They only need to land LM in
// the right valley, so they are simple and cheap, and smoothed against DEM noise.

#include <cstddef>
#include <span>
#include <vector>

namespace graincal::interpretation::detail {

struct CurveSketch {
    /// The data sorted by strain.
    std::vector<double> strain;
    std::vector<double> value;
    /// `value` smoothed by a centred running median of five points: it follows a peak but, unlike
    /// a moving average, ignores a single spike (a particle shooting off a wall).
    std::vector<double> smoothed;
    double strainMax = 0.0;
    /// The smallest strain scale the record can resolve: two mean strain spacings. A transient
    /// term narrower than this would be fitted to the noise of one or two points and then
    /// invent a spike of slope between them, so the fits bound their strain scales by it.
    double resolvableStrain = 0.0;
    /// Indices of the largest and smallest smoothed values.
    std::size_t maximumIndex = 0;
    std::size_t minimumIndex = 0;
    /// Mean value over the last fifth of the strain range: the residual level.
    double tailMean = 0.0;
    /// Largest |value|, the scale of the data.
    double valueScale = 0.0;
};

CurveSketch sketchCurve(std::span<const double> strain, std::span<const double> value);

/// Least-squares slope through the origin of the raw points with 0 < ε that come before
/// `endIndex` and whose smoothed |value| is below `levelFraction` of |value at endIndex|,
/// with at least the first `minimumPoints` positive-strain points used.
double initialSlope(const CurveSketch& sketch, std::size_t endIndex, double levelFraction,
                    std::size_t minimumPoints);

}  // namespace graincal::interpretation::detail

#include "curve_sketch.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace graincal::interpretation::detail {

CurveSketch sketchCurve(std::span<const double> strain, std::span<const double> value) {
    std::vector<std::size_t> order(strain.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t i, std::size_t j) { return strain[i] < strain[j]; });
    CurveSketch sketch;
    for (std::size_t i : order) {
        sketch.strain.push_back(strain[i]);
        sketch.value.push_back(value[i]);
    }
    const std::size_t n = sketch.strain.size();
    constexpr std::size_t halfWindow = 2;
    sketch.smoothed.resize(n);
    std::vector<double> window;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t first = i > halfWindow ? i - halfWindow : 0;
        const std::size_t last = std::min(n - 1, i + halfWindow);
        window.assign(sketch.value.begin() + static_cast<std::ptrdiff_t>(first),
                      sketch.value.begin() + static_cast<std::ptrdiff_t>(last) + 1);
        const auto middle = window.begin() + static_cast<std::ptrdiff_t>(window.size() / 2);
        std::nth_element(window.begin(), middle, window.end());
        sketch.smoothed[i] = *middle;
    }
    sketch.strainMax = sketch.strain.back();
    sketch.resolvableStrain =
        2.0 * (sketch.strainMax - sketch.strain.front()) / static_cast<double>(n - 1);
    const auto [minimum, maximum] =
        std::minmax_element(sketch.smoothed.begin(), sketch.smoothed.end());
    sketch.minimumIndex = static_cast<std::size_t>(minimum - sketch.smoothed.begin());
    sketch.maximumIndex = static_cast<std::size_t>(maximum - sketch.smoothed.begin());
    double tailSum = 0.0;
    std::size_t tailCount = 0;
    const double tailStart =
        sketch.strain.front() + 0.8 * (sketch.strainMax - sketch.strain.front());
    for (std::size_t i = 0; i < n; ++i) {
        if (sketch.strain[i] >= tailStart) {
            tailSum += sketch.value[i];
            ++tailCount;
        }
        sketch.valueScale = std::max(sketch.valueScale, std::abs(sketch.value[i]));
    }
    sketch.tailMean =
        tailCount > 0 ? tailSum / static_cast<double>(tailCount) : sketch.value.back();
    return sketch;
}

double initialSlope(const CurveSketch& sketch, std::size_t endIndex, double levelFraction,
                    std::size_t minimumPoints) {
    const double level = levelFraction * std::abs(sketch.smoothed[endIndex]);
    double sxx = 0.0;
    double sxy = 0.0;
    std::size_t used = 0;
    for (std::size_t i = 0; i < sketch.strain.size(); ++i) {
        if (!(sketch.strain[i] > 0.0)) continue;
        const bool early = i <= endIndex && std::abs(sketch.smoothed[i]) <= level;
        if (!early && used >= minimumPoints) break;
        sxx += sketch.strain[i] * sketch.strain[i];
        sxy += sketch.strain[i] * sketch.value[i];
        ++used;
    }
    return sxx > 0.0 ? sxy / sxx : 0.0;
}

}  // namespace graincal::interpretation::detail

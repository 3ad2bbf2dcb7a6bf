#include "curve_extrema.hpp"

#include <algorithm>
#include <cmath>

namespace graincal::interpretation::detail {

namespace {

// 2000 samples over 0–25 % strain resolve features 0.0125 % apart, finer than any DEM record.
constexpr int kScanSamples = 2000;

Extremum goldenSectionMaximum(const std::function<double(double)>& f, double lower, double upper) {
    const double inverseGolden = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = lower;
    double b = upper;
    double x1 = b - inverseGolden * (b - a);
    double x2 = a + inverseGolden * (b - a);
    double f1 = f(x1);
    double f2 = f(x2);
    for (int iteration = 0; iteration < 100 && (b - a) > 1e-12 * (1.0 + std::abs(b)); ++iteration) {
        if (f1 < f2) {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + inverseGolden * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - inverseGolden * (b - a);
            f1 = f(x1);
        }
    }
    const double x = 0.5 * (a + b);
    return {x, f(x)};
}

}  // namespace

Extremum maximumOnInterval(const std::function<double(double)>& f, double lower, double upper) {
    const double step = (upper - lower) / kScanSamples;
    int bestIndex = 0;
    double bestValue = f(lower);
    for (int i = 1; i <= kScanSamples; ++i) {
        const double value = f(lower + i * step);
        if (value > bestValue) {
            bestValue = value;
            bestIndex = i;
        }
    }
    const double a = lower + std::max(bestIndex - 1, 0) * step;
    const double b = lower + std::min(bestIndex + 1, kScanSamples) * step;
    const Extremum refined = goldenSectionMaximum(f, a, b);
    // An extreme on an end of the interval is where the scan found it; the search can only
    // approach it from inside.
    if (refined.value >= bestValue) return refined;
    return {lower + bestIndex * step, bestValue};
}

Extremum minimumOnInterval(const std::function<double(double)>& f, double lower, double upper) {
    const Extremum negated = maximumOnInterval([&f](double x) { return -f(x); }, lower, upper);
    return {negated.location, -negated.value};
}

double firstUpCrossing(const std::function<double(double)>& f, double level, double lower,
                       double upper) {
    const double step = (upper - lower) / kScanSamples;
    double previous = lower;
    for (int i = 1; i <= kScanSamples; ++i) {
        const double x = lower + i * step;
        if (f(x) >= level) {
            double a = previous;
            double b = x;
            for (int iteration = 0; iteration < 100; ++iteration) {
                const double middle = 0.5 * (a + b);
                if (f(middle) >= level) {
                    b = middle;
                } else {
                    a = middle;
                }
            }
            return 0.5 * (a + b);
        }
        previous = x;
    }
    return upper;
}

}  // namespace graincal::interpretation::detail

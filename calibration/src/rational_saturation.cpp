#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/calibration/correlations.hpp"
#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/linear_regression.hpp"

namespace graincal::calibration {

namespace {

constexpr double kLogCMin = -2.302585092994046;  // ln 0.1
constexpr double kLogCMax = 9.210340371976184;   // ln 1e4
constexpr int kScan = 81;
constexpr int kRefinements = 60;

struct Trial {
    double a = 0.0;
    double b = 0.0;
    double sse = std::numeric_limits<double>::infinity();
};

Trial fitForC(std::span<const double> x, std::span<const double> y, double c) {
    std::vector<double> s(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        s[i] = x[i] / (c + x[i]);
    const interpretation::LinearFit line = interpretation::fitLine(s, y);
    Trial t;
    if (!line.quality.ok) return t;
    t.a = line.intercept;
    t.b = line.slope;
    t.sse = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double r = y[i] - (t.a + t.b * s[i]);
        t.sse += r * r;
    }
    return t;
}

}  // namespace

RationalSaturationFit fitRationalSaturation(std::span<const double> x, std::span<const double> y) {
    interpretation::detail::requireSameLength("x", x, "y", y);
    interpretation::detail::requireAtLeast("x", x, 3, "to fit a, b and c");
    interpretation::detail::requireFinite("x", x);
    interpretation::detail::requireFinite("y", y);
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (x[i] < 0.0)
            throw std::invalid_argument("x[" + std::to_string(i) +
                                        "] = " + interpretation::detail::formatNumber(x[i]) +
                                        " must not be negative");
    }
    RationalSaturationFit fit;
    int bestIndex = -1;
    Trial best;
    for (int k = 0; k < kScan; ++k) {
        const double logC = kLogCMin + (kLogCMax - kLogCMin) * k / (kScan - 1);
        const Trial t = fitForC(x, y, std::exp(logC));
        if (t.sse < best.sse) {
            best = t;
            bestIndex = k;
        }
    }
    if (bestIndex < 0) {
        fit.quality.pointCount = x.size();
        fit.quality.parameterCount = 3;
        fit.quality.message = "all x values are equal: the law is undetermined";
        return fit;
    }
    // Golden-section search on ln c between the scan's neighbours of the best.
    const double step = (kLogCMax - kLogCMin) / (kScan - 1);
    double lo = kLogCMin + step * std::max(bestIndex - 1, 0);
    double hi = kLogCMin + step * std::min(bestIndex + 1, kScan - 1);
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    double p = hi - golden * (hi - lo);
    double q = lo + golden * (hi - lo);
    Trial tp = fitForC(x, y, std::exp(p));
    Trial tq = fitForC(x, y, std::exp(q));
    for (int i = 0; i < kRefinements; ++i) {
        if (tp.sse < tq.sse) {
            hi = q;
            q = p;
            tq = tp;
            p = hi - golden * (hi - lo);
            tp = fitForC(x, y, std::exp(p));
        } else {
            lo = p;
            p = q;
            tp = tq;
            q = lo + golden * (hi - lo);
            tq = fitForC(x, y, std::exp(q));
        }
    }
    double logC = kLogCMin + step * bestIndex;
    if (tp.sse < best.sse) {
        best = tp;
        logC = p;
    }
    if (tq.sse < best.sse) {
        best = tq;
        logC = q;
    }
    fit.a = best.a;
    fit.b = best.b;
    fit.c = std::exp(logC);
    std::vector<double> predicted(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        predicted[i] = fit.value(x[i]);
    fit.quality = interpretation::assessFit(y, predicted, 3);
    return fit;
}

}  // namespace graincal::calibration

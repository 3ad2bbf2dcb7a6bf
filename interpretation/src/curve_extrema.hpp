#pragma once
// Extremes and level crossings of a fitted curve on a strain interval. Fitted curves are smooth
// but may have several local extremes (a peak, then a residual plateau), so a dense scan finds
// the right neighbourhood and golden-section search polishes it.

#include <functional>

namespace graincal::interpretation::detail {

struct Extremum {
    double location;
    double value;
};

/// The largest value of f on [lower, upper].
Extremum maximumOnInterval(const std::function<double(double)>& f, double lower, double upper);

/// The smallest value of f on [lower, upper].
Extremum minimumOnInterval(const std::function<double(double)>& f, double lower, double upper);

/// The first x in [lower, upper] where f crosses `level` going up (f(lower) < level), refined by
/// bisection; returns `upper` when f never reaches the level.
double firstUpCrossing(const std::function<double(double)>& f, double level, double lower,
                       double upper);

}  // namespace graincal::interpretation::detail

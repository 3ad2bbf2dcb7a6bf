#include "graincal/interpretation/dilatancy.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace graincal::interpretation {

double dilatancyAngleDeg(double volumetricSlope) {
    const double sine = -volumetricSlope / (2.0 - volumetricSlope);
    if (!(std::abs(sine) <= 1.0)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return std::asin(sine) * 180.0 / std::numbers::pi;
}

}  // namespace graincal::interpretation

#pragma once
// Ordinary least-squares straight lines, the building block of the Janbu, Mohr–Coulomb and
// compression-index fits.

#include <span>

#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::interpretation {

struct LinearFit {
    double slope = 0.0;
    double intercept = 0.0;
    /// R² is the usual centred one, also for the line through the origin.
    FitQuality quality;
};

/// y = intercept + slope · x. Needs at least two points; x without spread gives ok = false.
LinearFit fitLine(std::span<const double> x, std::span<const double> y);

/// y = slope · x (intercept fixed at 0). Needs at least one point with x ≠ 0.
LinearFit fitLineThroughOrigin(std::span<const double> x, std::span<const double> y);

}  // namespace graincal::interpretation

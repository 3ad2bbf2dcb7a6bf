#pragma once
// The answer's uncertainty (CalibrationUncertainty): the plausible region of the parameter box,
// its projection on each parameter, its most probable point, and the sensitivities of the
// targets to the parameters at the answer.
//
// The region is found on a grid over the free dimensions of the unit box (E_p in log space; 801
// points in 1-D, 121² in 2-D, 31³, 13⁴), each interval's ends refined by bisection along its
// parameter from the outermost plausible grid point. A region in several pieces projects on
// the span of its pieces.

#include <span>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "objective.hpp"
#include "space.hpp"
#include "surrogate.hpp"

namespace graincal::calibration::detail {

struct UncertaintyInput {
    const Surrogate* surrogate = nullptr;
    std::span<const TargetSpec> targets;
    /// Per target: whether the region answers for it (calibrated and not given up).
    std::vector<bool> include;
    const SearchSpace* space = nullptr;
    double confiningPa = 0.0;
    double level = 0.9;
    ParticleParameters answer;
    /// Points looked at besides the grid (the search's answer, the verified one): a region
    /// narrower than the grid's spacing is still found.
    std::vector<ParticleParameters> extra;
};

CalibrationUncertainty computeUncertainty(const UncertaintyInput& input);

/// Whether `parameters` are plausible (see CalibrationUncertainty) for the included targets.
bool plausible(const UncertaintyInput& input, const ParticleParameters& parameters);

}  // namespace graincal::calibration::detail

#pragma once
// A verification: DEM at one candidate answer on several packings (seeds), summarised per
// target as the replicate mean, the sample standard deviation and the count, and judged against
// the tolerances on the mean.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "calibration_objective.hpp"
#include "graincal/optimizer/calibration.hpp"

namespace graincal::optimizer::detail {

bool sameParameters(const ParticleParameters& p, const ParticleParameters& q);
bool sameRequest(const MeasurementRequest& a, const MeasurementRequest& b);

struct Verification {
    ParticleParameters parameters;
    std::vector<double> predicted;  ///< the surrogate's, before the runs (empty if adopted)
    std::vector<Measurement> runs;
    std::vector<double> mean;     ///< per target; NaN without a usable run
    std::vector<double> scatter;  ///< sample standard deviation; 0 with fewer than two runs
    std::vector<int> count;
    double error = std::numeric_limits<double>::infinity();  ///< weighted normalised
    bool allWithin = false;
    std::string failure;  ///< the laboratory's first reason for a failed run
};

Verification summarise(std::span<const TargetSpec> targets, const ParticleParameters& parameters,
                       std::vector<double> predicted, std::vector<Measurement> runs);

/// Whether a verification that misses its tolerances may do so by noise alone: every target
/// within its tolerance plus `standardErrors` standard errors of its replicate mean (and at least
/// two runs, so that there is a scatter to judge by).
bool missMayBeNoise(std::span<const TargetSpec> targets, const Verification& v,
                    double standardErrors);

}  // namespace graincal::optimizer::detail

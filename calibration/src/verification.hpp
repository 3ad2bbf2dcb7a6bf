#pragma once
// A verification: DEM at one candidate answer on several packings (seeds), summarised per
// target as the replicate mean, the sample standard deviation and the count, and judged against
// the tolerances: on the mean, and by two one-sided t-tests (Schuirmann 1987) on the mean and
// its standard error:
//     within   |e| + t·SE ≤ tol        outside   |e| − t·SE > tol
// e = mean − target (relative for E), t the one-sided `level` quantile of Student's t on the
// scatter's degrees of freedom. The scatter is the replicates' pooled with that of verified
// points nearby (noise.hpp), so that three packings at a new point borrow the
// degrees of freedom of their neighbours.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "noise.hpp"
#include "objective.hpp"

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

/// The t-tests of one target's verified `mean` over `count` replicates. `scatter` is the pooled
/// replicate variance at the point in the surrogate's model variable (relative for E) with its
/// degrees of freedom; with less than one degree of freedom `fallbackVariance` (a typical
/// scatter) stands in, on one.
TargetVerdict judgeTarget(const TargetSpec& target, double mean, int count,
                          const PooledVariance& scatter, double fallbackVariance, double level);

}  // namespace graincal::optimizer::detail

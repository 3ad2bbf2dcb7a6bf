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
#include <utility>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "kriging.hpp"
#include "noise.hpp"
#include "objective.hpp"

namespace graincal::calibration::detail {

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

/// A target's tolerance band in the model variable at these parameters (ln(E/E_p) for E).
std::pair<double, double> toleranceBand(const TargetSpec& target,
                                        const ParticleParameters& parameters);
/// P(low ≤ expected response ≤ high) under the model's Student t.
double probabilityBetween(const KrigingPrediction& posterior, double low, double high);

/// What the model and the DEM say of one target at a point.
struct ModelJudgement {
    KrigingPrediction posterior;     ///< of the expected response (model variable)
    std::pair<double, double> band;  ///< the tolerance, model variable
    double replicateVariance = 0.0;  ///< one run's, scaled (model variable)
    double demMean = 0.0;            ///< the runs' mean there (NaN without)
    int demCount = 0;
    int replicates = 3;  ///< the runs the answer needs
};

/// The model's verdict on a target at a point, at the one-sided `level` (the Bonferroni share
/// of the verdict's): Within when P(expected response within tolerance) ≥ level, at least
/// `replicates` runs there and their mean within tolerance; Outside when that probability is
/// ≤ 1 − level and the runs' mean (if any) is outside too; else Unsettled. standardError is the
/// posterior scale (relative for E), degreesOfFreedom the t's; replicatesToSettle the runs there
/// that would make the scale small enough on the side the location is on, if location and
/// scatter stayed (the location's own uncertainty shrinks as one run's variance over the runs).
TargetVerdict judgeByModel(const TargetSpec& target, const ModelJudgement& judgement, double level);

}  // namespace graincal::calibration::detail

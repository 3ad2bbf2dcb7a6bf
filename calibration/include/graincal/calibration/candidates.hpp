#pragma once
// The points a calibration has tried, as a reader follows it: every distinct set of particle
// parameters among its measurements, with how many packings ran there and the weighted
// normalised error of their mean against the targets — the error the search minimises and the
// progress reports as the best error (calibration.hpp, step 3):
//     J = sqrt(Σ w_t e_t² / Σ w_t),   e_t = (value − target)/tol,  for E ln(E/E_t)/ln(1 + tol),
// at most 1 when every target is within tolerance. Only what was measured at the reference
// confining stress counts, as in the calibration itself.

#include <cstddef>
#include <span>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration {

struct CandidatePoint {
    ParticleParameters parameters;
    /// Positions in the measurements given, in their order: one per packing run here.
    std::vector<std::size_t> measurements;
    int failedRuns = 0;  ///< of them, the ones with no usable value for some calibrated target
    /// J of the replicate mean; +∞ when a calibrated target has no usable value here.
    double error = 0.0;
    bool withinTolerance = false;  ///< every calibrated target within tolerance on the mean
};

/// The candidates in the order they were first measured.
std::vector<CandidatePoint> candidatePoints(const CalibrationRequest& request,
                                            std::span<const Measurement> measurements);

}  // namespace graincal::calibration

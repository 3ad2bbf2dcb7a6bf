#pragma once
// The candidates a calibration has tried so far, as its progress shows them
// (graincal/calibration/candidates.hpp): one entry per set of particle parameters, in the
// order they were first run,
//     {"friction_deg", "E_MPa", "poisson", "rolling_resistance", "runs", "failed_runs",
//      "error" (the weighted normalised error of the replicate mean, null when it has none),
//      "within_tolerance", "run_ids"}.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::service {

/// `runIds[k]` is the run that gave `measurements[k]`.
nlohmann::json candidatesJson(const calibration::CalibrationRequest& request,
                              const std::vector<calibration::Measurement>& measurements,
                              const std::vector<std::int64_t>& runIds);

}  // namespace graincal::service

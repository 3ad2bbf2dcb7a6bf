#pragma once
// A sweep request: a lab spec (biaxial or triaxial) plus a `design` of particle parameters,
//   {"test": "biaxial", "sample": {...}, "confining_kPa": [50, 100, 200], ...,
//    "design": {"kind": "grid", "friction_deg": [10, 30], "E_MPa": [800, 3200],
//               "poisson": [0.25], "rolling_resistance": [0], "seeds": [1]}}
//   or {"kind": "lhs", "runs": 40, "friction_deg": [0, 60], "E_MPa": [100, 10000], "seed": 7}
// Every design point runs at every confining stress on every seed, one run each, so each run is
// a single-stress test a calibration can find in the cache.

#include "graincal/calibration/calibration.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace graincal::calibration {

struct SweepPlan {
    nlohmann::json baseSpec;  ///< canonical lab spec; parameters, seed and stress set per run
    std::vector<calibration::MeasurementRequest> requests;
    nlohmann::json canonical;  ///< the request with defaults filled in, as stored
};

/// Throws SpecError naming the field.
SweepPlan readSweepSpec(const nlohmann::json& spec);

/// The canonical lab spec of one request of the sweep.
nlohmann::json sweepRunSpec(const SweepPlan& plan, const calibration::MeasurementRequest& request);

/// {"friction_deg", "E_MPa", "poisson", "rolling_resistance", "seed", "confining_kPa"}.
nlohmann::json requestParameters(const calibration::MeasurementRequest& request);

}  // namespace graincal::calibration

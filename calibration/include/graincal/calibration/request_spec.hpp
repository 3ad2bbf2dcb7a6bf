#pragma once
// The calibration request (JSON, the public contract) read into calibration's structs, and the
// lab spec every DEM run of the calibration starts from. Units as the API speaks them: degrees,
// MPa, kPa. Refused before anything runs with the JSON pointer of the field at fault.
//
//   {"targets": {"friction_deg": 32, "E_MPa": 20, "E_definition": "E50",
//                "reference_confining_kPa": 100, "poisson": 0.3, "residual_friction_deg": null},
//    "tolerances": {"friction_deg": 1, "E_relative": 0.1, "poisson": 0.05},
//    "weights": {"friction": 1, "E": 1, "poisson": 1},
//    "test": "biaxial", "sample": {...as in a lab spec...}, "material": {density, restitution},
//    "axial_strain_max": 0.1,
//    "bounds": {"friction_deg": [0, 89], "E_MPa": [10, 100000], "poisson": [0.25, 0.25],
//               "rolling_resistance": [0, 0]},
//    "budget": {"max_runs": 60, "max_minutes": 15, "replicates": 3}}

#include "graincal/calibration/calibration.hpp"

#include <nlohmann/json.hpp>

namespace graincal::calibration {

struct CalibrationPlan {
    calibration::CalibrationRequest request;
    /// A canonical lab spec: the sample and test every run uses; particle parameters, seed and
    /// confining stress are set per run.
    nlohmann::json baseSpec;
    /// The request with every default filled in, as stored.
    nlohmann::json canonical;
};

/// Throws SpecError naming the field.
CalibrationPlan readCalibrationSpec(const nlohmann::json& spec);

/// The answer in the API's units and names ("status", "parameters", "predicted", "verified",
/// "scatter", "runs_used", "wall_seconds", "explanation", ...).
nlohmann::json calibrationAnswer(const calibration::CalibrationResult& result,
                                 const CalibrationPlan& plan);

}  // namespace graincal::calibration

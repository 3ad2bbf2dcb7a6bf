#pragma once
// The calibration's account of itself in plain words (SPEC §4: the parameters, predicted and
// verified values, the error against each target, the runs and time spent, the scatter over
// replicate packings, and — where a target is out of reach — that plainly, with the nearest
// reachable answer and what would reach it).

#include <span>
#include <string>
#include <vector>

#include "calibration_objective.hpp"
#include "calibration_search.hpp"
#include "calibration_space.hpp"
#include "calibration_surrogate.hpp"
#include "graincal/optimizer/calibration.hpp"

namespace graincal::optimizer::detail {

enum class StopReason {
    Converged,
    RunBudget,
    TimeBudget,
    Settled,
    IterationLimit,
    Cancelled,
    LaboratoryFailed
};

struct ExplanationInput {
    const CalibrationRequest* request = nullptr;
    std::span<const TargetSpec> targets;
    const SearchSpace* space = nullptr;
    const Surrogate* surrogate = nullptr;       ///< fitted to every measurement
    const CalibrationResult* result = nullptr;  ///< status, parameters and outcomes filled in
    std::span<const TargetRange> ranges;        ///< per target, surrogate and data joined
    /// Per target, what it alone would need (the search with only its weight); filled when the
    /// targets conflict.
    std::span<const SurrogateAnswer> alone;
    bool conflict = false;  ///< every target reachable alone, not all together
    StopReason stop = StopReason::Converged;
    std::string laboratoryFailure;  ///< the laboratory's reason, for LaboratoryFailed
};

std::string explainCalibration(const ExplanationInput& input);

/// "φ_μ = 35.0°, E_p = 2.00 GPa, ν_p = 0.25, μ_r = 0".
std::string describeParameters(const ParticleParameters& parameters);

}  // namespace graincal::optimizer::detail

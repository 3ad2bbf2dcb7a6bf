#pragma once
// The calibration's account of itself in plain words (SPEC §4: the parameters, predicted and
// verified values, the error against each target, the runs and time spent, the scatter over
// replicate packings, and — where a target is out of reach — that plainly, with the nearest
// reachable answer and what would reach it).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "graincal/calibration/calibration.hpp"
#include "objective.hpp"
#include "search.hpp"
#include "space.hpp"
#include "surrogate.hpp"

namespace graincal::calibration::detail {

/// A target whose definition gave no value on most of the runs that measured anything, and
/// what the other definitions of its quantity gave on the same runs.
struct UnmeasuredDefinition {
    std::size_t target = 0;
    int runs = 0;     ///< runs that measured something
    int missing = 0;  ///< of those, without a value under the target's definition
    struct Alternative {
        std::string request;  ///< the request that asks for it: "poisson_definition secant50"
        std::string name;     ///< "Poisson's ratio ν50"
        int measured = 0;     ///< runs with a value under it
    };
    std::vector<Alternative> alternatives;
};

struct ExplanationInput {
    const CalibrationRequest* request = nullptr;
    std::span<const TargetSpec> targets;
    const SearchSpace* space = nullptr;
    const Surrogate* surrogate = nullptr;  ///< fitted to every measurement
    /// Status, stop, parameters and outcomes filled in (remedies and conflict before the
    /// explanation is made: remedyFor and conflictAccount).
    const CalibrationResult* result = nullptr;
    std::span<const TargetRange> ranges;  ///< per target, surrogate and data joined
    /// Per target, what it alone would need (the search with only its weight); filled when the
    /// targets conflict.
    std::span<const SurrogateAnswer> alone;
    bool conflict = false;          ///< every target reachable alone, not all together
    std::string laboratoryFailure;  ///< the laboratory's reason, for LaboratoryFailed
    std::optional<UnmeasuredDefinition> unmeasured;  ///< for DefinitionNotMeasured
};

/// What would take target `target`, out of reach, toward its value (none when no bound would).
std::optional<BoundsRemedy> remedyFor(const ExplanationInput& input, std::size_t target);
/// With conflicting targets (input.alone filled): the parameter they pull apart on, and which
/// targets pin it.
ConflictAccount conflictAccount(const ExplanationInput& input);

std::string explainCalibration(const ExplanationInput& input);

/// "φ_μ = 35.0°, E_p = 2.00 GPa, ν_p = 0.25, μ_r = 0".
std::string describeParameters(const ParticleParameters& parameters);

/// printf of one number.
std::string format(const char* pattern, double value);
/// "1 run", "3 runs".
std::string plural(int n, const char* one, const char* many);

// The sentences about the answer's uncertainty (explanation_uncertainty.cpp), made
// from the result's fields.

/// "At 90 %, the parameters whose expected responses meet every target lie in φ_μ 31.2–35.8°
/// (peak friction pins it: 0.41 tolerances per 1°) and ...; the most probable is ...".
std::string intervalsSentence(const ExplanationInput& input);
/// "the packings scatter too much to settle E50 (mean 21.3 MPa ± 8 %) with this budget: 11
/// replicates would, or 3.7 times the grains per sample with 3".
std::string unsettledSentence(const ExplanationInput& input);
/// "DEM at the nearest candidates misses by more than the scatter allows: ...".
std::string evidenceSentence(const ExplanationInput& input);

}  // namespace graincal::calibration::detail

#pragma once
// What runs a run: the parts the queue, the workers and the ranks need to validate a spec and run
// it. Production runs the DEM lab (graincal/lab/runner.hpp, demRunBackend()); tests and
// benchmarks put a small deterministic backend in its place, so the HTTP and queue behaviour is
// checked without minutes-long simulations and without depending on which specs the DEM lab
// accepts. (A calibration measures through a calibration::MeasurementSource, DemMeasurements
// being the one that queues runs here; "lab" is the virtual laboratory itself.)

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "graincal/lab/runner.hpp"

namespace graincal::service {

/// Runs a canonical spec on the calling thread, reporting progress and polling cancellation
/// through the hooks; returns the result JSON with "status": "ok" or "failed".
using LabRunner =
    std::function<nlohmann::json(const nlohmann::json& canonicalSpec, const lab::LabHooks& hooks)>;

struct RunBackend {
    /// Validates a spec and returns its canonical form; throws contract::SpecError.
    std::function<nlohmann::json(const nlohmann::json& spec)> canonicalSpec;
    /// The virtual test a canonical spec runs ("triaxial", ...), stored as the run's kind.
    std::function<std::string(const nlohmann::json& canonicalSpec)> testKind;
    /// Cached results are reused only under the same engine and interpretation versions.
    std::string engineVersion;
    std::string interpretationVersion;
    LabRunner run;
    /// The most wall time a run of this spec may take before its worker stops it and it fails
    /// with reason_code "timeout" (run_execution.hpp); nullopt or empty: no limit.
    std::function<std::optional<std::chrono::milliseconds>(const nlohmann::json& canonicalSpec)>
        wallTimeLimit = {};
};

/// The laboratory with every run limited to `limit` (`--run-timeout`), whatever its spec says.
RunBackend withWallTimeLimit(RunBackend laboratory, std::chrono::milliseconds limit);

/// The DEM laboratory as a backend: canonicalLabSpec, testKind, engineVersion(),
/// interpretationVersion() and runLab, its wall-time limit from the spec's step budget.
RunBackend demRunBackend();

}  // namespace graincal::service

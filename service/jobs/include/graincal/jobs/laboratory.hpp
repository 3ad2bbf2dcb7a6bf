#pragma once
// What the server needs from the laboratory, as replaceable parts. Production uses the service's
// lab (graincal/service/lab_runner.hpp); tests and benchmarks put a small deterministic lab in
// its place, so the HTTP and queue behaviour is checked without minutes-long simulations and
// without depending on which specs the real lab accepts.

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

#include "graincal/lab/runner.hpp"

namespace graincal::server {

/// Runs a canonical spec on the calling thread, reporting progress and polling cancellation
/// through the hooks; returns the result JSON with "status": "ok" or "failed".
using LabRunner = std::function<nlohmann::json(const nlohmann::json& canonicalSpec,
                                               const service::LabHooks& hooks)>;

struct Laboratory {
    /// Validates a spec and returns its canonical form; throws service::SpecError.
    std::function<nlohmann::json(const nlohmann::json& spec)> canonicalSpec;
    /// The virtual test a canonical spec runs ("triaxial", ...), stored as the run's kind.
    std::function<std::string(const nlohmann::json& canonicalSpec)> testKind;
    /// Cached results are reused only under the same engine and interpretation versions.
    std::string engineVersion;
    std::string interpretationVersion;
    LabRunner run;
};

/// The service's laboratory: canonicalLabSpec, testKind, engineVersion(),
/// interpretationVersion() and runLab.
Laboratory serviceLaboratory();

}  // namespace graincal::server

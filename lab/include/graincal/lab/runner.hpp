#pragma once
// Folder map — lab/, the virtual laboratory: gradings, packings, samples, the oedometer and the
// biaxial/triaxial tests (on engine/), the lab spec (declared in contract/) read into them, the
// runner below, the lab report (curves interpreted with interpretation/) and the CSV/VTK outputs.
// It may include engine/, contract/, interpretation/ and store/ (packings are cached there);
// calibration/ and service/ use it through this header.
//
// The laboratory as the service sees it: a lab spec in JSON (the public contract, in the field's
// units: kPa, MPa, mm, degrees) is validated and made canonical, then run. Everything the HTTP
// API, the job queue, the command line and the calibration need from the lab goes through here.

#include "graincal/contract/spec_error.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/snapshot.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace graincal::lab {

/// The version of the physics (graincal/engine/version.hpp) and of the interpretation of its
/// curves (graincal/interpretation/interpretation_version.hpp): a stored result is served from the
/// cache only when both are the current ones.
std::string engineVersion();
std::string interpretationVersion();

/// Validates a lab spec and returns its canonical form: every default filled in, unknown fields
/// refused, keys sorted (nlohmann::json objects are), numbers in the API's units. Two specs that
/// run the same test have the same canonical form, so its text is the cache key.
nlohmann::json canonicalLabSpec(const nlohmann::json& spec);

/// "packing", "oedometer", "biaxial" or "triaxial", of a canonical spec.
std::string testKind(const nlohmann::json& canonicalSpec);

struct LabProgress {
    std::string phase;          ///< e.g. "packing", "isotropic 100 kPa", "shear 100 kPa"
    double percent = 0.0;       ///< 0–100 over the whole run
    double etaSeconds = -1.0;   ///< < 0 when unknown
    double axialStrain = -1.0;  ///< < 0 when not shearing
};

/// A generated packing, to keep: `key` is the hash of `specJson` (what made it).
struct StoredPacking {
    std::string key;
    std::string specJson;
    std::string text;  ///< "x y z r" rows (lab::writePackingText)
    std::size_t particles = 0;
    double porosity = 0.0;
    double coordinationNumber = 0.0;
};

struct LabHooks {
    std::function<void(const LabProgress&)>
        progress;                     ///< may be empty; called from the run's thread
    std::function<bool()> cancelled;  ///< may be empty; polled every few thousand steps
    /// Where to read and write packings keyed by their spec (may be empty: always generate).
    /// loadPacking returns the stored text, or "" when there is none.
    std::function<std::string(const std::string& key)> loadPacking;
    std::function<void(const StoredPacking&)> storePacking;
    /// What the generation friction search learned for one grading and sample (the key names
    /// them, any seed or target), and where to keep what it learns (both may be empty).
    std::function<std::vector<lab::GenerationTrial>(const std::string& relationKey)>
        loadGenerationTrials;
    std::function<void(const std::string& relationKey, std::uint64_t seed, double targetPorosity,
                       const std::vector<lab::GenerationTrial>& trials)>
        storeGenerationTrials;
    /// Grain snapshots (VTK output): every oedometer stage, and the shear tests at these axial
    /// strains. Outputs only: they do not change the result, so they are not part of the spec.
    lab::SnapshotSink snapshot;
    std::vector<double> snapshotStrains;
};

/// Runs a canonical spec on the calling thread. Never throws for a simulation that fails: the
/// result has "status": "failed" (or "cancelled" when the hook asked), a "reason", and what the
/// run had reached. Throws SpecError only if the spec is not valid.
nlohmann::json runLab(const nlohmann::json& canonicalSpec, const LabHooks& hooks = {});

}  // namespace graincal::lab

#pragma once
// A lab spec read into the engine's plain structs, with its canonical JSON beside it. One reader
// does both, so what is validated is exactly what runs.

#include "graincal/lab/oedometer.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/shear_test.hpp"

#include "graincal/contract/lab_spec_table.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace graincal::lab::detail {

struct LabPlan {
    std::string test;  ///< packing, oedometer, biaxial, triaxial
    lab::Mode mode = lab::Mode::PlaneStrain;
    lab::PackingSpec packing;
    std::optional<std::string> packingFile;
    lab::OedometerSpec oedometer;
    lab::ShearTestSpec shear;
    /// The spec's identity (the cache key's text): every field, defaults filled in, but
    /// numerics.threads, which changes how fast a run goes and never what it gives.
    nlohmann::json canonical;
    /// numerics.threads as the spec gave it (1 when it did not): how this run is executed.
    int threads = 1;
    /// What made the packing (mode, sample, grain elasticity, walls, engine version): its cache
    /// key.
    nlohmann::json packingKey;
    /// The packing key without what differs between packings of one grading and sample (seed,
    /// target porosity, tolerance, generation friction): what the friction search learns under.
    nlohmann::json relationKey;
};

/// The test and mode a spec asks for (refused with its own message when they disagree).
contract::detail::Variant labSpecVariant(const nlohmann::json& spec);

/// Validates and reads a spec; throws SpecError naming the field.
LabPlan readLabSpec(const nlohmann::json& spec);

}  // namespace graincal::lab::detail

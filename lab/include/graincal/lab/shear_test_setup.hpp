#pragma once
// A shear test's sample as runLab() would set it up from a lab spec — its packing (from the spec's
// file, the hooks' cache, or generated and then stored) and the conditions the test runs under —
// for tools that drive the engine themselves, such as the engine benchmark, without the lab spec's
// internal plan.

#include "graincal/lab/conditions.hpp"
#include "graincal/lab/packing.hpp"
#include "graincal/lab/runner.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace graincal::lab {

struct ShearTestSetup {
    lab::Mode mode = lab::Mode::PlaneStrain;
    lab::Packing packing;
    lab::TestConditions conditions;
    /// Where the packing came from: "file PATH", "cache KEY" or "generated KEY".
    std::string packingSource;
};

/// For a biaxial or triaxial spec; throws SpecError naming the field when the spec is invalid or
/// asks for another test.
ShearTestSetup shearTestSetup(const nlohmann::json& spec, const LabHooks& hooks = {});

}  // namespace graincal::lab

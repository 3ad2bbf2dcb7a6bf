#pragma once
// Where a run's packing comes from: the spec's packing file, the cache (keyed by what made it),
// or a fresh generation that is then stored.

#include "graincal/lab/lab_spec.hpp"
#include "graincal/lab/runner.hpp"

#include <string>

namespace graincal::lab::detail {

/// `source` says which: "file PATH", "cache KEY" or "generated KEY".
lab::Packing obtainPacking(const LabPlan& plan, const LabHooks& hooks,
                           const lab::RunControl& generation, std::string& source);

}  // namespace graincal::lab::detail

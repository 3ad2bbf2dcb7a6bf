#pragma once
// Files a run leaves beside its JSON result: the curves as CSV (one file per test stage) and
// grain snapshots as legacy VTK polydata, which ParaView opens (grains as points with radius and
// velocity — use a Glyph filter with sphere glyphs scaled by radius — and contact forces as lines
// between centres and contact points with the force vector and magnitude).

#include "graincal/lab/snapshot.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace graincal::lab {

/// Writes the result's curves; returns the files written.
std::vector<std::filesystem::path> writeCurvesCsv(const nlohmann::json& result,
                                                  const std::filesystem::path& directory);

/// Writes <label>_grains.vtk and <label>_contacts.vtk; returns them.
std::vector<std::filesystem::path> writeVtkSnapshot(const lab::Snapshot& snapshot,
                                                    const std::filesystem::path& directory);

}  // namespace graincal::lab

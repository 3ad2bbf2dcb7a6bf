#pragma once
// Whether a sample can be packed, from what the store already measured: a study (a calibration
// or a sweep) whose porosity no seed it will use packs to is refused before any of its runs,
// with the range each seed packed to and what would be accepted. A relative density always
// packs (it is placed in each seed's own range), and a seed the store knows nothing of yet is
// not refused: its first packing measures the range and keeps it for the next request.

#include "graincal/store/store.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace graincal::lab {

struct Unpackable {
    std::uint64_t seed = 0;
    double target = 0, tolerance = 0, densest = 0, loosest = 0;
    std::string message;  ///< what is wrong and what would be accepted
};

/// The first of `seeds` on which the store's trials show that the porosity target of
/// `canonicalLabSpec` lies outside the range the seed packs to; empty when none does or nothing
/// is known. (A spec, not the lab plan: the plan's engine headers bring Eigen, which the HTTP
/// layer's headers break when they come first — resolv.h's _res macro, through httplib.)
std::optional<Unpackable> knownUnpackable(const nlohmann::json& canonicalLabSpec,
                                          const std::vector<std::uint64_t>& seeds,
                                          db::Store& store);

/// Whether the spec's sample is asked as a porosity (not a relative density, a generation
/// friction or a packing file): only then can it be unpackable.
bool asksPorosity(const nlohmann::json& canonicalLabSpec);

/// The packing test of a shear or oedometer spec's sample on `seed`: the fields a packing test
/// has, as the spec gives them, so that it is the packing the spec's runs take from the cache
/// and its trials land where knownUnpackable looks.
nlohmann::json packingTestOf(const nlohmann::json& canonicalLabSpec, std::uint64_t seed);

}  // namespace graincal::lab

#pragma once
// What a calibration reads from a shear test's result: one calibration::Measurement per confining
// stress, keyed by the particle parameters and packing seed of the spec that made it.

#include "graincal/calibration/calibration.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace graincal::calibration {

/// The particle parameters of an object that names them as the API does ("friction_deg",
/// "E_MPa", "poisson", "rolling_resistance"): a lab spec's material, an answer's parameters.
calibration::ParticleParameters particleParametersFrom(const nlohmann::json& named);

/// The particle parameters of a canonical lab spec.
calibration::ParticleParameters particleParametersOf(const nlohmann::json& canonicalSpec);

/// `spec` with these particle parameters, seed and confining stresses (kPa) written in.
nlohmann::json withParticleParameters(nlohmann::json spec,
                                      const calibration::ParticleParameters& parameters,
                                      std::uint64_t seed, const std::vector<double>& confiningKPa);

/// One measurement per stage of a biaxial or triaxial result (ok = false, with the reason, for a
/// failed run, a failed stage or a fit that did not work). E is the soil's (plane strain
/// converted); `fromCache` is left false.
std::vector<calibration::Measurement> measurementsOf(const nlohmann::json& result);

}  // namespace graincal::calibration

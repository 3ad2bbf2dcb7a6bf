#pragma once
// What a calibration reads from a shear test's result: one calibration::Measurement per confining
// stress, keyed by the particle parameters and packing seed of the spec that made it; and from an
// oedometer's, E_oed^ref (and K0^nc) at the reference stress, as the soil report reads them too.

#include "graincal/calibration/calibration.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>

#include <string>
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

/// The oedometer spec of a shear spec's packing: every field the lab spec table gives an
/// oedometer of that mode, taken from the shear spec (material, sample and seed included), with
/// these loading stages (kPa) and no unload-reload.
nlohmann::json oedometerSpecOf(const nlohmann::json& shearSpec, const nlohmann::json& stagesKPa);

/// What is wrong with oedometer stages for reading E_oed at `referenceKPa` (empty: nothing): at
/// least five, increasing, the reference between the geometric means of the first two and of
/// the last two (E_oed is read between stages). `referenceName` is the request's field of it.
std::string oedometerStagesProblem(const std::vector<double>& stagesKPa, double referenceKPa,
                                   const std::string& referenceName);

struct OedometerReading {
    double tangentMPa = NAN;  ///< E_oed: the loading curve's tangent at sigma1 = reference
    double k0 = NAN;          ///< sigma_h / sigma_v there
    std::string problem;      ///< why not (a failed run, a curve that does not bracket it)
};

/// E_oed and K0 of an oedometer's result on primary loading at sigma1 = `referenceKPa`.
OedometerReading readOedometer(const nlohmann::json& result, double referenceKPa);

/// An oedometer result as a calibration's oedometer measurement (MeasurementTest::Oedometer,
/// read at sigma1 = `referenceKPa`, keyed by its spec's particle parameters and seed); nullopt
/// for a result without a spec.
std::optional<calibration::Measurement> oedometerMeasurementOf(const nlohmann::json& result,
                                                               double referenceKPa);

}  // namespace graincal::calibration

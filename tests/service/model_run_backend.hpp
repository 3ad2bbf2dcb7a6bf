#pragma once
// A laboratory for the tests of sweeps and calibrations: its specs are the real lab's
// (lab::canonicalLabSpec, so requests are read and cached exactly as in production) and
// its runs answer from a closed-form micro→macro model resembling the study (SPEC §3), in the
// result format the calibration reads (service/measurements.hpp), one stage per confining
// stress:
//     φ_peak = 4.97 + 17.49 φ_μ/(10.756 + 0.37 φ_μ) + 14 (1 − exp(−μ_r/0.08))   (eq. 4.17)
//     φ_res  = 5.00 + 270.4 φ_μ/(91.5 + 21.41 φ_μ)                               (eq. 4.18)
//     E50    = 0.68 E_p^(2/3) σ_c^(1/3) (0.2 + 0.8 φ_μ/(15 + φ_μ)),   E_i = 1.8 E50
//     ν      = 0.42 − 0.18 φ_μ/(20 + φ_μ) + 0.1 (ν_p − 0.25)
// and an oedometer answers its stages with E_oed(σ1) = A σ1^(1/3) (the loading curve that
// integrates it), A such that
//     E_oed  = 0.9 E50(σ1) (1.3 − 0.4 φ_μ/(20 + φ_μ))      (0.93 E50 at φ_μ 35°)
// So a sweep or a calibration goes through the real request parsing, queue, cache,
// correlations and optimizer in seconds, against parameters the test knows. A run can be made
// to last, reporting progress and polling cancellation meanwhile, for the tests that cancel or
// stop in the middle of a study.

#include <atomic>
#include <memory>

#include "graincal/calibration/calibration.hpp"
#include "graincal/jobs/run_backend.hpp"

namespace graincal::service::testing {

inline constexpr const char* kSyntheticEngineVersion = "synthetic-lab-1";
inline constexpr const char* kSyntheticInterpretationVersion = "synthetic-interpretation-1";

/// Shared by copies of the laboratory and the test.
struct SyntheticLabControl {
    std::atomic<int> runs{0};             ///< times the runner was called
    std::atomic<int> runMilliseconds{0};  ///< how long each run lasts
};

double syntheticPeakFrictionDeg(const calibration::ParticleParameters& particles);
double syntheticSecantModulusPa(const calibration::ParticleParameters& particles,
                                double confiningPa);
double syntheticPoissonRatio(const calibration::ParticleParameters& particles);
/// E_oed at sigma1 = `stressPa` of the model's oedometer.
double syntheticOedometerModulusPa(const calibration::ParticleParameters& particles,
                                   double stressPa);

RunBackend modelRunBackend(std::shared_ptr<SyntheticLabControl> control);

}  // namespace graincal::service::testing

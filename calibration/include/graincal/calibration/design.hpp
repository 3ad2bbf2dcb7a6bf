#pragma once
// Designs of virtual experiments: which particle parameters a sweep runs.
//
// - gridDesign: the Cartesian product of a list of values per parameter (the study's sweep was
//   one list, φ_μ ∈ {0, 5, 10, 15, 30, 45, 60, 75, 89}°, at one E_p, ν_p and μ_r).
// - latinHypercube: McKay, Beckman & Conover (1979). Each parameter's range is cut into `runs`
//   equal strata and every stratum is sampled exactly once, the strata paired at random between
//   parameters; so each parameter alone is covered evenly with any number of runs, unlike a
//   grid. E_p is stratified in log space (its ranges span decades, and the response goes with
//   ln E_p). Deterministic for a seed, on every platform (its own 64-bit generator, no
//   implementation-defined distribution).
// - sweepRequests: a design run at several confining stresses on several packings (seeds).

#include <cstdint>
#include <span>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration {

/// Values per parameter; an empty list keeps ParticleParameters' default for that parameter.
struct ParameterLists {
    std::vector<double> frictionDeg;
    std::vector<double> youngModulusPa;
    std::vector<double> poissonRatio;
    std::vector<double> rollingResistance;
};

/// Every combination, φ_μ varying slowest and μ_r fastest. Throws std::invalid_argument for a
/// value that is not finite or outside the parameter's physical range (naming the list).
std::vector<ParticleParameters> gridDesign(const ParameterLists& lists);

/// `runs` points, one per stratum of each parameter; a parameter with lower == upper takes that
/// value. Throws std::invalid_argument for runs < 1 or unusable bounds.
std::vector<ParticleParameters> latinHypercube(int runs, const ParameterBounds& bounds,
                                               std::uint64_t seed);

/// Every design point at every confining stress on every seed, the seed varying fastest.
std::vector<MeasurementRequest> sweepRequests(std::span<const ParticleParameters> design,
                                              std::span<const double> confiningPa,
                                              std::span<const std::uint64_t> seeds);

}  // namespace graincal::calibration

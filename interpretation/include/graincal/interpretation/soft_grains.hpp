#pragma once
// Stages of an oedometer test where the grains are too soft for the stress (SPEC §2). With a
// particle modulus of 800 MPa the overlaps grow so large at a few MPa that the nominal void
// ratio (from disk areas, or e0 − (1 + e0) ε_v) goes to zero and below: the packing is then no
// longer a granular skeleton with voids but interpenetrating grains, and nothing read from those
// stages describes a soil. Such stages are flagged, never clipped or hidden: a stage is flagged
// when its nominal void ratio is ≤ 0, or when the mean overlap exceeds `overlapLimit` (1 % by
// default) of the mean particle radius (a stage exactly at the limit is not flagged). The cure
// is a stiffer particle (raise E_p).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace graincal::interpretation {

inline constexpr double kDefaultOverlapLimit = 0.01;

struct SoftGrainFlag {
    std::size_t stage = 0;
    double verticalStressPa = 0.0;
    double voidRatio = 0.0;
    /// Mean overlap / mean radius (NaN when not recorded).
    double overlapRatio = 0.0;
    bool voidRatioNonPositive = false;
    bool overlapTooLarge = false;
    /// Says what crossed which limit, and to raise E_p.
    std::string message;
};

/// One flag per offending stage, in stage order. `overlapRatio` is either one value per stage or
/// empty (overlaps not recorded: only the void ratio is checked). Throws std::invalid_argument
/// when the arrays do not pair up or overlapLimit is not positive.
std::vector<SoftGrainFlag> flagSoftGrains(std::span<const double> verticalStressPa,
                                          std::span<const double> voidRatio,
                                          std::span<const double> overlapRatio,
                                          double overlapLimit = kDefaultOverlapLimit);

}  // namespace graincal::interpretation

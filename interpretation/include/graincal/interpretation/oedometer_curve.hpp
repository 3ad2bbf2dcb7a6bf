#pragma once
// Interpretation of an oedometer (K0) test, stage by stage (SPEC §2, study §4.1):
//   - compression indices κ, λ as strain indices and, over the stages with e > 0, as void-ratio
//     indices (compression_indices.hpp);
//   - the preconsolidation stress σ_p by Pacheco Silva on both curves (pacheco_silva.hpp);
//   - the oedometric modulus E_oed = dσ_v/dε_v along the curve, Janbu's law fitted to it
//     (janbu.hpp), and K0 = σ_h/σ_v per stage;
//   - the soft-grain flags (soft_grains.hpp).
//
// E_oed between consecutive stages k and k+1 is (σ_{k+1} − σ_k)/(ε_{k+1} − ε_k), the central
// difference about the interval's middle, reported at the geometric mean stress √(σ_k σ_{k+1})
// because the stages double (the middle of the interval in log σ). An interval whose strain
// does not increase has no meaningful modulus; it is counted in skippedModulusIntervals and
// left out rather than reported as an infinite or negative stiffness.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "graincal/interpretation/compression_indices.hpp"
#include "graincal/interpretation/janbu.hpp"
#include "graincal/interpretation/pacheco_silva.hpp"
#include "graincal/interpretation/soft_grains.hpp"

namespace graincal::interpretation {

/// One oedometer record, one entry per stage, in loading order.
struct OedometerCurve {
    std::vector<double> verticalStressPa;
    /// Vertical (= volumetric) strain from the unloaded sample, compression positive.
    std::vector<double> verticalStrain;
    /// Nominal void ratio; may reach zero and below with soft grains.
    std::vector<double> voidRatio;
    /// Lateral wall stress; empty when not recorded (then no K0).
    std::vector<double> lateralStressPa;
    /// Mean overlap / mean radius; empty when not recorded (then only e is checked).
    std::vector<double> overlapRatio;
};

struct OedometerOptions {
    std::size_t virginWindow = 3;
    double atmosphericPressurePa = kAtmosphericPressurePa;
    double overlapLimit = kDefaultOverlapLimit;
    /// e0 for Pacheco Silva; the first stage's e when not given.
    std::optional<double> initialVoidRatio;
    double initialStrain = 0.0;
};

struct OedometricModulus {
    /// √(σ_k σ_{k+1}).
    double stressPa = 0.0;
    double modulusPa = 0.0;
    std::size_t fromStage = 0;
    std::size_t toStage = 0;
};

/// E_oed between consecutive stages (see above). Throws std::invalid_argument when the arrays
/// differ in length, hold fewer than two stages, or the stresses are not positive and increasing.
std::vector<OedometricModulus> oedometricModuli(std::span<const double> verticalStressPa,
                                                std::span<const double> verticalStrain);

/// K0 = σ_h/σ_v per stage. Throws when the arrays differ in length or σ_v is not positive.
std::vector<double> earthPressureCoefficients(std::span<const double> verticalStressPa,
                                              std::span<const double> lateralStressPa);

struct OedometerInterpretation {
    CompressionIndices strainIndices;
    CompressionIndices voidRatioIndices;
    PachecoSilvaResult preconsolidationFromStrain;
    PachecoSilvaResult preconsolidationFromVoidRatio;
    std::vector<OedometricModulus> moduli;
    std::size_t skippedModulusIntervals = 0;
    /// Janbu's law fitted to `moduli` (quality.ok = false with fewer than two).
    JanbuFit modulusLaw;
    /// Empty when the lateral stress was not recorded.
    std::vector<double> earthPressureCoefficient;
    std::vector<SoftGrainFlag> softGrainFlags;
};

/// Everything above from one record. Throws std::invalid_argument when the per-stage arrays do
/// not pair up (lateral stress and overlap may be empty), hold fewer than virginWindow + 2
/// stages, or the stresses are not positive and increasing.
OedometerInterpretation interpretOedometer(const OedometerCurve& curve,
                                           const OedometerOptions& options = {});

}  // namespace graincal::interpretation

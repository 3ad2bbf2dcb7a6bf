#pragma once
// Compression indices of an oedometer curve: the slopes of the recompression (κ) and virgin
// compression (λ) parts against log10 σ_v, either as void-ratio indices (κ = −de/dlog10 σ, the
// C_r and C_c of the laboratory) or as strain indices (κ_ε, λ_ε = dε/dlog10 σ). The study uses
// κ and C_r, λ and C_c as synonyms; note that Cam-clay's κ and λ are per natural logarithm, i.e.
// these values divided by ln 10. The strain form is the one to trust with DEM grains that are too
// soft: their nominal void ratio goes negative at a few MPa (SPEC §2), while the strain stays
// meaningful, so the void-ratio indices use only the stages with e > 0.
//
// How the ranges are picked. An oedometer record is ~16 doubling stages with a smooth bend
// between the two lines, and the virgin part may hold only the last 3–4 stages. Three readings
// were compared on synthetic curves (κ = 0.002, λ = 0.05, σ_p = 3 MPa, 1 kPa–32.8 MPa, bends of
// 0.01–0.3 decades, strain noise up to 0.001):
//   - a continuous two-segment (hinge) least-squares fit, breakpoint scanned: both slopes are
//     pulled toward each other by the bend (κ +15 %, λ −5 % at a 0.15-decade bend; λ −23 %,
//     σ_p −38 % at 0.3), because the short virgin segment absorbs curved stages;
//   - slopes of sliding windows of 3 stages: λ as the steepest window is within 1–9 % and the
//     Pacheco Silva σ_p built on it within 1–7 % in every noiseless case, but κ as the first
//     window is ruined by noise (noise per stage is as large as κ's change per stage);
//   - the hinge's breakpoint only to delimit κ, read as a line over every stage at least one
//     doubling (log10 2) below the breakpoint: κ within 3 % for bends up to 0.15 decade (14 % at
//     0.3) and within 20 % under strain noise 0.0005, as large as one stage's recompression.
// So: λ is the steepest least-squares slope over `virginWindow` consecutive stages (the
// "steepest straight part of the virgin line"), that line is the virgin line Pacheco Silva
// extends; κ is the least-squares slope of the stages at least one doubling below the hinge's
// breakpoint (or, with fewer than three of them, of those below the breakpoint).

#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "graincal/interpretation/fit_quality.hpp"

namespace graincal::interpretation {

/// y = anchorValue + slopePerDecade · (log10 σ − log10 anchorStressPa), in the curve's own
/// variable (e or ε), so a void-ratio line has a negative slope.
struct SemiLogLine {
    double slopePerDecade = 0.0;
    double anchorStressPa = 1.0;
    double anchorValue = 0.0;

    double valueAt(double stressPa) const;
    /// The stress at which the line reaches `value` (requires a non-zero slope).
    double stressAt(double value) const;
};

struct CompressionIndices {
    /// κ (or κ_ε), positive when the sample compresses.
    double recompressionIndex = std::numeric_limits<double>::quiet_NaN();
    /// λ (or λ_ε), positive when the sample compresses.
    double virginCompressionIndex = std::numeric_limits<double>::quiet_NaN();
    SemiLogLine recompressionLine;
    SemiLogLine virginLine;
    /// Where the two-segment fit bends (a rough σ_p, not the Pacheco Silva one).
    double breakStressPa = std::numeric_limits<double>::quiet_NaN();
    /// Stages (indices into the input, inclusive) each line was read from.
    std::size_t recompressionFirstStage = 0;
    std::size_t recompressionLastStage = 0;
    std::size_t virginFirstStage = 0;
    std::size_t virginLastStage = 0;
    FitQuality recompressionQuality;
    FitQuality virginQuality;
    bool ok = false;
    std::string message;
};

/// κ_ε and λ_ε from the vertical strain per stage. Throws std::invalid_argument when the arrays
/// differ in length, hold fewer than virginWindow + 2 stages, virginWindow < 2, or the stresses
/// are not positive and increasing.
CompressionIndices strainCompressionIndices(std::span<const double> verticalStressPa,
                                            std::span<const double> verticalStrain,
                                            std::size_t virginWindow = 3);

/// κ and λ from the nominal void ratio per stage, over the stages with e > 0 only (ok = false
/// with a message when too few remain). Throws as strainCompressionIndices.
CompressionIndices voidRatioCompressionIndices(std::span<const double> verticalStressPa,
                                               std::span<const double> voidRatio,
                                               std::size_t virginWindow = 3);

}  // namespace graincal::interpretation

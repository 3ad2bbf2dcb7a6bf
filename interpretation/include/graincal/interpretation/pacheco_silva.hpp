#pragma once
// Preconsolidation stress by the construction of Pacheco Silva (1970), the study's choice
// (its Fig. 4.2), on the e–log σ curve or on the ε–log σ curve:
//   1. a horizontal line at the initial state (e = e0, or ε = 0);
//   2. the virgin compression line extended back to meet it at A;
//   3. from A vertically to the curve, at B;
//   4. from B horizontally to the virgin line, at C; σ_p is the stress at C.
// Between stages the curve is interpolated linearly in log σ (the curve is plotted that way).
// On an ε–log σ plot the construction is the same with ε growing downward. Unlike Casagrande's
// construction it needs no point of maximum curvature, which on a 16-stage DEM record would be
// read from two or three points. For a sharply bilinear curve it returns σ_p slightly below the
// intersection of the two lines: by (κ/λ)² · log10(σ_p/σ_0) decades, σ_0 being the stress at
// which the recompression line is at the initial level. On a smooth bend B lands on the bend
// and σ_p comes out above the intersection, the more so the smaller κ/λ (A then sits close to
// the corner): +7 % for κ/λ = 0.04 with a 0.15-decade bend, +12 % for κ/λ = 0.03.
//
// The virgin line comes from compression_indices.hpp (its steepest straight part).
//
// Pacheco Silva, F. (1970), Uma nova construção gráfica para a determinação da pressão de
// pré-adensamento de uma amostra de solo, 4º Congresso Brasileiro de Mecânica dos Solos e
// Engenharia de Fundações, Rio de Janeiro.

#include <limits>
#include <optional>
#include <span>
#include <string>

#include "graincal/interpretation/compression_indices.hpp"

namespace graincal::interpretation {

/// A point of the construction: a stress and the curve variable (e or ε) there.
struct ConstructionPoint {
    double stressPa = std::numeric_limits<double>::quiet_NaN();
    double value = std::numeric_limits<double>::quiet_NaN();
};

struct PachecoSilvaResult {
    double preconsolidationStressPa = std::numeric_limits<double>::quiet_NaN();
    ConstructionPoint a;
    ConstructionPoint b;
    ConstructionPoint c;
    /// A fell before the first stage, so B is the first stage's value (the curve is not
    /// extrapolated); σ_p is then a bound rather than a reading.
    bool beforeFirstStage = false;
    bool ok = false;
    std::string message;
};

/// On the ε–log σ curve. `virginLine` is in strain (positive slope); `initialStrain` is the
/// level of step 1 (0 by default: the strain is measured from the unloaded sample).
PachecoSilvaResult pachecoSilvaFromStrain(std::span<const double> verticalStressPa,
                                          std::span<const double> verticalStrain,
                                          const SemiLogLine& virginLine,
                                          double initialStrain = 0.0);

/// On the e–log σ curve, over the stages with e > 0. `virginLine` is in void ratio (negative
/// slope); `initialVoidRatio` is e0 (by default, the first stage's e).
PachecoSilvaResult pachecoSilvaFromVoidRatio(std::span<const double> verticalStressPa,
                                             std::span<const double> voidRatio,
                                             const SemiLogLine& virginLine,
                                             std::optional<double> initialVoidRatio = {});

}  // namespace graincal::interpretation

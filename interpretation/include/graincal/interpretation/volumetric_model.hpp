#pragma once
// The study's volumetric strain–axial strain model (eq. 4.11), the same construction as the
// deviator model (deviator_model.hpp): a hyperbola plus a transient term that dies out,
//
//     ε_v(ε) = ε / (1/s + ε/ε_res)  +  h · ε · exp(−(ε/g)^f).
//
// Sign convention: compression positive (ε_v > 0 is a loss of volume, or of area in plane
// strain). The hyperbola starts with slope s and tends to the residual volumetric strain ε_res,
// the volume at which the sample shears without further change (critical state). s and ε_res
// share their sign, otherwise the denominator vanishes at ε = −ε_res/s and the curve has a pole:
// a loose, contractive sample has s > 0, ε_res > 0; a dense, dilative one s < 0, ε_res < 0
// ("the slope term changes sign", study §4.2). The transient term (slope h at the origin,
// extreme at ε = g · f^(−1/f)) shapes the start: with h < 0 the dense sample dilates from the
// first increment, as the study's low-confinement plane-strain curves do (and then ν > 0.5);
// with h > |s| it first contracts and then dilates, the textbook dense-sand curve. The study
// asks |h| ≥ |1 − 2ν_i| (eq. 4.12–4.13); that is a statement about the sign of the initial slope,
// so the fit does not impose it and reports the initial slope s + h instead.
//
// The initial slope is dε_v/dε at ε = 0 = s + h; its elastic reading depends on the test:
//     triaxial (ε_v = ε_1 + 2ε_3, dε_3/dε_1 = −ν):               s + h = 1 − 2ν
//     plane strain (ε_v = ε_1 + ε_3, dε_3/dε_1 = −ν/(1 − ν)):    s + h = (1 − 2ν)/(1 − ν)
// The study writes the hyperbola's slope as 1 − 2ν_i, its 3D form.
//
// Reference: Albuquerque, B. C. P. (2016), MSc dissertation, Universidade de Brasília (the
// study in shared/seed), eq. 4.11–4.13 and eq. 4.22.

namespace graincal::optimizer {

struct VolumetricModel {
    /// s, the hyperbola's initial slope (positive: contractive).
    double hyperbolicSlope = 0.0;
    /// ε_res, the hyperbola's asymptote, same sign as s.
    double residualVolumetricStrain = 0.0;
    /// h, the transient term's initial slope, of either sign; 0 for the hyperbola alone.
    double transientSlope = 0.0;
    /// g > 0, the transient term's strain scale.
    double transientStrain = 1.0;
    /// f > 0, the transient term's sharpness.
    double transientExponent = 1.0;

    /// ε_v(ε), compression positive.
    double volumetricStrain(double axialStrain) const;

    /// dε_v/dε.
    double slope(double axialStrain) const;

    /// dε_v/dε at ε = 0: s + h.
    double initialSlope() const { return hyperbolicSlope + transientSlope; }
};

}  // namespace graincal::optimizer

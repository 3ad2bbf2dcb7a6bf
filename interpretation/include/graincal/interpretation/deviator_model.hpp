#pragma once
// The study's deviator–axial strain model (eq. 4.10), a Duncan–Chang hyperbola plus a
// softening term:
//
//     q(ε) = ε / (1/E_h + ε/σ_res)  +  c · ε · exp(−(ε/b)^a)
//            └── Duncan & Chang (1970), eq. 4.8 ──┘  └── softening, eq. 4.9 ──┘
//
// The hyperbola passes through the origin with slope E_h and tends to the residual strength
// σ_res; the softening term also starts at the origin, with slope c, rises to its own maximum at
// ε = b · a^(−1/a) (value c · b · a^(−1/a) · e^(−1/a); the study prints "b/a", which agrees only
// for a = 1) and decays to zero, so that the sum has a peak and softens to σ_res. a controls how
// brittle the softening is (larger a, sharper drop), b where it happens, c how much strength it
// adds. c = 0 is the pure hyperbola (no softening). The initial tangent modulus of the whole curve
// is E_h + c (the study's "E_i", obtained from the derivative of eq. 4.10 at ε → 0).
//
// References: Albuquerque, B. C. P. (2016), MSc dissertation, Universidade de Brasília (the
// study in shared/seed), eq. 4.8–4.10; Duncan, J. M. & Chang, C.-Y. (1970), Nonlinear analysis
// of stress and strain in soils, J. Soil Mech. Found. Div. ASCE 96, 1629–1653.

namespace graincal::optimizer {

struct DeviatorModel {
    /// E_h, the hyperbola's initial slope (the study's E_i of eq. 4.8).
    double hyperbolicModulusPa = 0.0;
    /// σ_res, the hyperbola's asymptote: the deviator the curve tends to at large strain.
    double residualStrengthPa = 0.0;
    /// c, the softening term's initial slope (Pa, since c·ε is a stress); 0 for no softening.
    double softeningModulusPa = 0.0;
    /// a > 0, the sharpness of the softening.
    double softeningExponent = 1.0;
    /// b > 0, the strain scale of the softening.
    double softeningStrain = 1.0;

    /// q(ε) in Pa. For ε < 0 (noise around the start) the softening term uses |ε| in the power,
    /// which keeps the curve defined and odd about the origin.
    double deviatorPa(double axialStrain) const;

    /// dq/dε in Pa.
    double tangentModulusPa(double axialStrain) const;

    /// dq/dε at ε = 0: E_h + c.
    double initialTangentModulusPa() const { return hyperbolicModulusPa + softeningModulusPa; }
};

}  // namespace graincal::optimizer

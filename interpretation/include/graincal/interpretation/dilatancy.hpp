#pragma once
// Dilatancy angle from the slope of a volumetric curve, compression positive.
//
// With the Mohr–Coulomb plastic potential g = (σ_1 − σ_3) − (σ_1 + σ_3) sin ψ and the flow rule
// dε = λ ∂g/∂σ (plastic strains, compression positive):
//   plane strain (ε_2 = 0): dε_1 = λ(1 − sin ψ), dε_3 = −λ(1 + sin ψ), so with ε_v = ε_1 + ε_3
//       dε_v/dε_1 = −2 sin ψ / (1 − sin ψ);
//   triaxial compression (σ_2 = σ_3, both corners of the potential active, Koiter's rule):
//       dε_1 = 2λ(1 − sin ψ), dε_2 = dε_3 = −λ(1 + sin ψ), so with ε_v = ε_1 + 2ε_3
//       dε_v/dε_1 = −4λ sin ψ / (2λ(1 − sin ψ)) = −2 sin ψ / (1 − sin ψ) again.
// Both invert to the same expression,
//       sin ψ = −(dε_v/dε_1) / (2 − dε_v/dε_1),
// provided ε_v is the test's own volumetric strain (area strain in plane strain, volume strain
// in triaxial). It is the sin ψ = ε̇_v/(ε̇_v − 2ε̇_1) of Schanz & Vermeer (1996), Angles of
// friction and dilatancy of sand, Géotechnique 46(1), there written compression negative.
//
// The total slope of the curve is used for the plastic one: at the steepest dilation, past the
// peak, the elastic increments are small (the usual laboratory reading). A contractive slope
// gives a negative angle; a slope above 1 would need the sample to contract laterally, which a
// compression test cannot do, and gives NaN.

namespace graincal::interpretation {

/// ψ in degrees from dε_v/dε_1 (compression positive); see above for both test geometries.
double dilatancyAngleDeg(double volumetricSlope);

}  // namespace graincal::interpretation

// results/ owns the pure functions from a result (as the server reports it) to what is drawn
// and tabled: models, series, Mohr circles, parameter rows, the curves' CSV. It may import
// contract/ (the declared curve columns); no DOM, no api/, no page.
//
// The study's models of a biaxial curve (its eq. 4.8–4.13), evaluated from the fitted
// parameters the server reports under each stage's "fits", to draw them over the data.
//
// deviator:    q(ε)  = ε / (1/E_h + ε/σ_res) + c ε exp(−(ε/b)^a)
//   a Duncan–Chang hyperbola (initial tangent E_h, asymptote σ_res) plus a softening term that
//   adds c to the initial tangent and dies away past ε ≈ b; c = 0 means no softening.
// volumetric:  εv(ε) = ε / (1/s + ε/εv_res) + h ε exp(−(ε/g)^f)
//   the same shape for the volumetric strain (compression positive); dense samples have
//   h > 0 and s, εv_res < 0: they contract first (initial slope s + h), then dilate.

const finiteOr = (value, fallback) => (Number.isFinite(value) ? value : fallback);

function hyperbola(strain, initialTangent, asymptote) {
  const compliance = 1 / initialTangent + strain / finiteOr(asymptote, Infinity);
  return strain / compliance;
}

function transient(strain, amplitude, scale, exponent) {
  if (!Number.isFinite(amplitude) || amplitude === 0) return 0;
  return amplitude * strain * Math.exp(-((strain / scale) ** exponent));
}

/** q in kPa at axial strain ε (a fraction), from fits.deviator; null without a usable fit. */
export function deviatorModel(fit) {
  if (!fit || !Number.isFinite(fit.E_h_kPa)) return null;
  const { E_h_kPa, sigma_res_kPa, c_kPa, a, b } = fit;
  return (strain) => hyperbola(strain, E_h_kPa, sigma_res_kPa) + transient(strain, c_kPa, b, a);
}

/** εv (a fraction, compression positive) at axial strain ε, from fits.volumetric. */
export function volumetricModel(fit) {
  if (!fit || !Number.isFinite(fit.s)) return null;
  const { s, ev_res, h, g, f } = fit;
  return (strain) => hyperbola(strain, s, ev_res) + transient(strain, h, g, f);
}

/** n + 1 evenly spaced strains from 0 to the last one measured. */
export function strainGrid(maxStrain, intervals) {
  return Array.from({ length: intervals + 1 }, (_, k) => (maxStrain * k) / intervals);
}

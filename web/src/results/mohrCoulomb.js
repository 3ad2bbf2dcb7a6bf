// The Mohr–Coulomb picture of a shear result: for each confining stress the circle of the peak
// state (σ3 = confining stress, σ1 = σ3 + q_peak), and the envelopes τ = c + σ tan φ that the
// server regressed over the circles for peak and residual.

const CIRCLE_INTERVALS = 90;

/** The upper half of a Mohr circle, with σ increasing so that it plots as one line. */
export function mohrCircle(sigma3, sigma1, intervals = CIRCLE_INTERVALS) {
  const centre = (sigma1 + sigma3) / 2;
  const radius = Math.abs(sigma1 - sigma3) / 2;
  const x = [];
  const y = [];
  for (let k = 0; k <= intervals; k += 1) {
    const angle = Math.PI * (1 - k / intervals);
    x.push(centre + radius * Math.cos(angle));
    y.push(radius * Math.sin(angle));
  }
  return { x, y };
}

/** τ along the envelope at the given normal stresses, or null for an envelope not reported. */
export function envelopeLine(envelope, sigmaMax) {
  if (!envelope || !Number.isFinite(envelope.friction_angle_deg)) return null;
  const cohesion = Number.isFinite(envelope.cohesion_kPa) ? envelope.cohesion_kPa : 0;
  const slope = Math.tan((envelope.friction_angle_deg * Math.PI) / 180);
  return { x: [0, sigmaMax], y: [cohesion, cohesion + slope * sigmaMax] };
}

/** Series for the τ–σ plot: {label, role: "circle"|"envelope", stage?, x: σ kPa, y: τ kPa}. */
export function mohrCoulombSeries(result) {
  const series = [];
  let sigmaMax = 0;
  (result?.stages ?? []).forEach((stage, index) => {
    const sigma3 = stage?.confining_kPa;
    const q = stage?.peak?.q_kPa;
    if (!Number.isFinite(sigma3) || !Number.isFinite(q)) return;
    const sigma1 = sigma3 + q;
    sigmaMax = Math.max(sigmaMax, sigma1);
    series.push({
      label: `σ₃ = ${sigma3} kPa, peak`,
      role: "circle",
      stage: index,
      ...mohrCircle(sigma3, sigma1),
    });
  });
  if (series.length === 0) return series;
  for (const [name, key] of [
    ["peak", "peak"],
    ["residual", "residual"],
  ]) {
    const line = envelopeLine(result.envelope?.[key], sigmaMax * 1.05);
    if (line) series.push({ label: `${name} envelope`, role: "envelope", envelope: key, ...line });
  }
  return series;
}

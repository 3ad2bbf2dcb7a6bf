// The verifying runs of an answer (one per replicate packing, at the reference stress) as plot
// series: q–ε1 and εv–ε1 with each replicate's fitted models, and the Mohr circles of their
// peaks beside the envelope the target friction angle asks for (c = 0). A replicate keeps one
// colour across the three plots; each is labelled by its packing seed.

import { envelopeLine, mohrCircle } from "../../results/mohrCoulomb.js";
import { shearPlotSeries } from "../../results/shearSeries.js";

const seedOf = (run) => run?.result?.spec?.sample?.seed ?? run?.spec?.sample?.seed;

function relabel(series, index, name) {
  return series.map((one) => ({
    ...one,
    stage: index,
    label: one.role === "model" ? `${name} (fit)` : name,
  }));
}

/**
 * @param {object[]} runs the verifying runs (GET /api/runs/<id>), each with its result
 * @param {number} [targetFrictionDeg] the peak friction asked for, drawn as an envelope
 * @returns {{deviator: object[], volumetric: object[], mohr: object[]}}
 */
export function verificationSeries(runs, targetFrictionDeg) {
  const deviator = [];
  const volumetric = [];
  const mohr = [];
  let sigmaMax = 0;
  runs.forEach((run, index) => {
    if (!run?.result) return;
    const name = `seed ${seedOf(run) ?? index + 1} (run ${run.id})`;
    const shear = shearPlotSeries(run.result);
    deviator.push(...relabel(shear.deviator, index, name));
    volumetric.push(...relabel(shear.volumetric, index, name));
    const stage = run.result.stages?.[0];
    const sigma3 = stage?.confining_kPa;
    const q = stage?.peak?.q_kPa;
    if (Number.isFinite(sigma3) && Number.isFinite(q)) {
      sigmaMax = Math.max(sigmaMax, sigma3 + q);
      mohr.push({
        label: `${name}, peak`,
        role: "circle",
        stage: index,
        ...mohrCircle(sigma3, sigma3 + q),
      });
    }
  });
  if (mohr.length > 0 && Number.isFinite(targetFrictionDeg)) {
    const line = envelopeLine(
      { friction_angle_deg: targetFrictionDeg, cohesion_kPa: 0 },
      sigmaMax * 1.05,
    );
    mohr.push({
      label: `target φ = ${targetFrictionDeg}°`,
      role: "envelope",
      envelope: "peak",
      ...line,
    });
  }
  return { deviator, volumetric, mohr };
}

/** The runs that verified the answer: the candidate at the answer's parameters. */
export function verifyingRunIds(candidates, parameters) {
  if (!Array.isArray(candidates) || !parameters) return [];
  const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b), 1e-300);
  const match = candidates.find(
    (c) =>
      same(c.friction_deg, parameters.friction_deg) &&
      same(c.E_MPa, parameters.E_MPa) &&
      same(c.poisson, parameters.poisson) &&
      same(c.rolling_resistance, parameters.rolling_resistance),
  );
  return match?.run_ids ?? [];
}

// A calibration's answer, per target: what was asked and its tolerance, what the surrogate
// predicted, what DEM verified (the mean over the replicate packings, their scatter and each
// replicate), the error and the verdict; and per parameter the value found with its interval
// when the answer gives one. Pure: the page tables and draws these rows.

import { modulusName } from "../../lists/targetSummary.js";

const TARGETS = [
  { name: "friction_deg", label: "Peak friction angle φ_peak", unit: "°", decimals: 2 },
  { name: "residual_friction_deg", label: "Residual friction angle φ_res", unit: "°", decimals: 2 },
  { name: "E_MPa", label: "Young's modulus E", unit: "MPa", digits: 4 },
  { name: "poisson", label: "Poisson's ratio ν", unit: "–", decimals: 3 },
  { name: "psi_deg", label: "Dilatancy angle ψ", unit: "°", decimals: 2 },
  { name: "m", label: "Stress exponent m of E50", unit: "–", decimals: 3 },
  { name: "E_oed_MPa", label: "Oedometer modulus E_oed^ref", unit: "MPa", digits: 4 },
];

export const PARAMETERS = [
  { name: "friction_deg", label: "Interparticle friction φ_μ", unit: "°", decimals: 2 },
  { name: "E_MPa", label: "Particle modulus E_p", unit: "MPa", digits: 4 },
  { name: "poisson", label: "Particle Poisson's ratio ν_p", unit: "–", decimals: 3 },
  { name: "rolling_resistance", label: "Rolling resistance μ_r", unit: "–", decimals: 3 },
];

const finiteOrNull = (value) => (Number.isFinite(value) ? value : null);

/**
 * The value of a verification replicate that measures a target: its own field, under the
 * request's definitions; for E, answers that predate E_MPa in replicates name it by definition.
 */
export function replicateValue(replicate, target, request) {
  if (target !== "E_MPa" || Number.isFinite(replicate.E_MPa)) return replicate[target];
  const definition = request?.targets?.E_definition ?? "E50";
  return replicate[definition === "initial" ? "E_initial_MPa" : `${definition}_MPa`];
}

/** ± tolerance in the target's units (E's is relative to the target). */
export function absoluteTolerance(target, asked, tolerances) {
  if (target === "friction_deg" || target === "residual_friction_deg")
    return tolerances?.friction_deg ?? 1;
  if (target === "E_MPa") return (tolerances?.E_relative ?? 0.1) * asked;
  if (target === "psi_deg") return tolerances?.psi_deg ?? 2;
  if (target === "m") return tolerances?.m ?? 0.05;
  if (target === "E_oed_MPa") return (tolerances?.E_oed_relative ?? 0.1) * asked;
  return tolerances?.poisson ?? 0.05;
}

function labelOf(target, request) {
  const definition = request?.targets?.friction_definition;
  if (target.name === "E_MPa") return `Young's modulus ${modulusName(request)}`;
  if (target.name === "friction_deg" && definition && definition !== "fitted_peak")
    return `Friction angle (${definition.replace("_", " ")})`;
  return target.label;
}

/**
 * @returns {object[]} one row per target the request asked for: {name, label, unit, asked,
 *   tolerance, lower, upper, predicted, verified, scatter, replicates: number[], count, error,
 *   within, reachable, relaxed, decimals|digits}
 */
export function targetRows(answer, request) {
  const targets = request?.targets ?? answer?.request?.targets ?? {};
  const tolerances = request?.tolerances ?? answer?.request?.tolerances ?? {};
  const verification = Array.isArray(answer?.verification) ? answer.verification : [];
  const relaxed = new Set(answer?.relaxed ?? []);
  return TARGETS.filter((t) => Number.isFinite(targets[t.name])).map((t) => {
    const asked = targets[t.name];
    const tolerance = absoluteTolerance(t.name, asked, tolerances);
    const replicates = verification
      .filter((v) => v.ok !== false)
      .map((v) => replicateValue(v, t.name, request ?? answer?.request))
      .filter(Number.isFinite);
    return {
      ...t,
      label: labelOf(t, request ?? answer?.request),
      asked,
      tolerance,
      lower: asked - tolerance,
      upper: asked + tolerance,
      predicted: finiteOrNull(answer?.predicted?.[t.name]),
      verified: finiteOrNull(answer?.verified?.[t.name]),
      scatter: finiteOrNull(answer?.scatter?.[t.name]),
      replicates,
      count: replicates.length,
      error: finiteOrNull(answer?.error?.[t.name]),
      within: answer?.within_tolerance?.[t.name] ?? null,
      reachable: answer?.reachable?.[t.name] ?? null,
      relaxed: relaxed.has(t.name),
    };
  });
}

/** An interval as [lower, upper] from the forms an answer may give ({lower, upper} or a pair). */
export function intervalOf(value) {
  if (Array.isArray(value) && value.length === 2) return value;
  if (value && typeof value === "object") {
    const lower = value.lower ?? value.low ?? value.min;
    const upper = value.upper ?? value.high ?? value.max;
    if (Number.isFinite(lower) && Number.isFinite(upper)) return [lower, upper];
  }
  return null;
}

/**
 * One row per particle parameter: {name, label, unit, value, interval: [lo, hi] | null,
 * openBelow, openAbove (the interval reaches that end of the bounds searched), pinnedBy (the
 * target that moves most with it), best (the most probable point's value), fixed}. The interval
 * and best point are the answer's uncertainty region when it gives one (answer.uncertainty).
 */
export function parameterRows(answer, request) {
  const region = answer?.uncertainty ?? {};
  const intervals = region.intervals ?? answer?.intervals ?? {};
  const bounds = request?.bounds ?? answer?.request?.bounds ?? {};
  return PARAMETERS.map((p) => {
    const bound = bounds[p.name];
    const interval = intervals[p.name];
    return {
      ...p,
      value: finiteOrNull(answer?.parameters?.[p.name]),
      interval: intervalOf(interval),
      openBelow: Boolean(interval?.at_lower_bound),
      openAbove: Boolean(interval?.at_upper_bound),
      pinnedBy: interval?.pinned_by ?? null,
      best: finiteOrNull(region.best?.[p.name]),
      fixed: (Array.isArray(bound) && bound[0] === bound[1]) || interval?.free === false,
    };
  });
}

/** The answer's statistical verdict on a target, when it gives one (answer.verdicts). */
export function verdictOf(answer, target) {
  const verdict = answer?.verdicts?.[target];
  if (!verdict || typeof verdict !== "object") return null;
  return {
    settled: verdict.settled ?? null,
    standardError: finiteOrNull(verdict.standard_error),
    replicatesToSettle: Number.isFinite(verdict.replicates_to_settle)
      ? verdict.replicates_to_settle
      : null,
    grainsToSettle: finiteOrNull(verdict.grains_to_settle),
  };
}

/** What would settle each unsettled target, in words ("cannot settle at this size"). */
export function settlingAdvice(answer) {
  const rows = targetRows(answer, answer?.request);
  const advice = [];
  for (const row of rows) {
    const verdict = verdictOf(answer, row.name);
    if (verdict?.settled !== "unsettled") continue;
    const ways = [];
    if (verdict.replicatesToSettle > 0)
      ways.push(`${verdict.replicatesToSettle} replicate packings`);
    if (verdict.grainsToSettle > 0)
      ways.push(`samples of about ${Math.round(verdict.grainsToSettle)} grains`);
    advice.push(
      `${row.label}: the packings scatter too much to tell whether it is met` +
        (ways.length ? `; ${ways.join(" or ")} would settle it.` : "."),
    );
  }
  return advice;
}

/**
 * The sensitivities of the answer's uncertainty as a table: {parameters, rows: [{target,
 * cells: [{value: tolerances per step, derivative, unit}]}], steps}, or null without them.
 */
export function sensitivityTable(answer) {
  const sensitivities = answer?.uncertainty?.sensitivities ?? answer?.sensitivities;
  if (!sensitivities || typeof sensitivities !== "object") return null;
  const targets = Object.keys(sensitivities);
  const parameters = PARAMETERS.map((p) => p.name).filter((name) =>
    targets.some((t) => sensitivities[t]?.[name] !== undefined),
  );
  if (parameters.length === 0) return null;
  return {
    parameters,
    steps: answer?.uncertainty?.steps ?? null,
    rows: targets.map((target) => ({
      target,
      cells: parameters.map((name) => {
        const cell = sensitivities[target]?.[name];
        if (Number.isFinite(cell)) return { value: cell, derivative: null, unit: null };
        return {
          value: finiteOrNull(cell?.tolerances_per_step),
          derivative: finiteOrNull(cell?.derivative),
          unit: cell?.unit ?? null,
        };
      }),
    })),
  };
}

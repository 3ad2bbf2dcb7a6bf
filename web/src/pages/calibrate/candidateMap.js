// The candidates a calibration tried, as points on the φ_μ–E_p plane (E_p on a log scale, as the
// search treats it), coloured by the weighted normalised error of their runs' mean: at most 1
// when every target is within tolerance (green), worse towards red, grey for a point whose runs
// gave no usable value.

const GOOD = [46, 160, 67];
const MIDDLE = [240, 180, 40];
const BAD = [200, 40, 40];
export const NO_VALUE_COLOUR = "#9aa4ad";
/** Errors at and beyond this are drawn in the reddest colour. */
export const WORST_ERROR = 10;

const mix = (a, b, t) => a.map((v, k) => Math.round(v + (b[k] - v) * t));
const rgb = ([r, g, b]) => `rgb(${r}, ${g}, ${b})`;

/** Colour of an error: green up to 1 (within tolerance), then yellow at 3 and red at 10 (log). */
export function errorColour(error) {
  if (!Number.isFinite(error)) return NO_VALUE_COLOUR;
  if (error <= 1) return rgb(GOOD);
  const t = Math.min(1, Math.log10(error) / Math.log10(WORST_ERROR));
  return t < 0.5 ? rgb(mix(GOOD, MIDDLE, t / 0.5)) : rgb(mix(MIDDLE, BAD, (t - 0.5) / 0.5));
}

function range(bound, values, log) {
  const finite = values.filter((v) => Number.isFinite(v) && (!log || v > 0));
  let [low, high] = Array.isArray(bound) && bound.length === 2 ? bound : [NaN, NaN];
  if (!(high > low)) {
    low = finite.length ? Math.min(...finite) : log ? 1 : 0;
    high = finite.length ? Math.max(...finite) : log ? 10 : 1;
  }
  if (log && low <= 0) low = Math.min(...finite.filter((v) => v > 0), high / 1000);
  if (high === low) {
    high = log ? high * 2 : high + 1;
    low = log ? low / 2 : low - 1;
  }
  return [low, high];
}

/**
 * @param {object[]} candidates progress.candidates: {friction_deg, E_MPa, error, runs, run_ids, within_tolerance}
 * @param {object} bounds the request's bounds: friction_deg and E_MPa as [lower, upper]
 * @param {object} [answer] the answer's parameters, to mark the point it chose
 */
export function candidatePlotModel(candidates, bounds, answer) {
  const list = Array.isArray(candidates) ? candidates : [];
  const frictionDomain = range(
    bounds?.friction_deg,
    list.map((c) => c.friction_deg),
    false,
  );
  const modulusDomain = range(
    bounds?.E_MPa,
    list.map((c) => c.E_MPa),
    true,
  );
  const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(Math.abs(a), Math.abs(b), 1e-300);
  const points = list.map((c) => ({
    friction_deg: c.friction_deg,
    E_MPa: c.E_MPa,
    error: Number.isFinite(c.error) ? c.error : null,
    runs: c.runs ?? c.run_ids?.length ?? 1,
    runIds: c.run_ids ?? [],
    within: Boolean(c.within_tolerance),
    colour: errorColour(c.error),
    answer:
      Boolean(answer) && same(c.friction_deg, answer.friction_deg) && same(c.E_MPa, answer.E_MPa),
  }));
  return { frictionDomain, modulusDomain, points };
}

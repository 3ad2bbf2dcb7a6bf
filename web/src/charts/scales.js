// Axis scales and ticks for the page's SVG plots (the candidate map, the tolerance bands):
// linear or base-10 logarithmic, from data values to pixels, with "nice" tick values.

/** A scale from [min, max] in data to [from, to] in pixels; log: base 10 (min > 0). */
export function scale(min, max, from, to, { log = false } = {}) {
  const f = log ? Math.log10 : (v) => v;
  const a = f(min);
  const b = f(max);
  const span = b - a || 1;
  const map = (value) => from + ((f(value) - a) / span) * (to - from);
  map.min = min;
  map.max = max;
  map.log = log;
  return map;
}

/** About `count` round values covering [min, max] (1, 2 or 5 times a power of ten apart). */
export function linearTicks(min, max, count = 5) {
  if (!(max > min)) return [min];
  const rough = (max - min) / count;
  const power = 10 ** Math.floor(Math.log10(rough));
  const step = [1, 2, 5, 10].map((k) => k * power).find((s) => s >= rough) ?? 10 * power;
  const ticks = [];
  for (let v = Math.ceil(min / step) * step; v <= max + step * 1e-9; v += step)
    ticks.push(Number(v.toPrecision(12)));
  return ticks;
}

/** Powers of ten in [min, max], and 2 and 5 times them when there are few decades. */
export function logTicks(min, max) {
  const ticks = [];
  const low = Math.floor(Math.log10(min));
  const high = Math.ceil(Math.log10(max));
  const factors = high - low <= 2 ? [1, 2, 5] : [1];
  for (let p = low; p <= high; p += 1)
    for (const k of factors) {
      const v = Number((k * 10 ** p).toPrecision(12));
      if (v >= min * (1 - 1e-9) && v <= max * (1 + 1e-9)) ticks.push(v);
    }
  return ticks;
}

/** [min, max] of the finite values, widened by `margin` of the span (or ±1 % of one value). */
export function extent(values, margin = 0.05) {
  const finite = values.filter(Number.isFinite);
  if (finite.length === 0) return [0, 1];
  let min = Math.min(...finite);
  let max = Math.max(...finite);
  if (min === max) {
    const pad = Math.abs(min) * 0.01 || 1;
    return [min - pad, max + pad];
  }
  const pad = (max - min) * margin;
  min -= pad;
  max += pad;
  return [min, max];
}

// How numbers and times read on the page: a fixed number of significant digits for measured
// quantities, a dash for what was not reported.

export const MISSING = "—";

export function formatNumber(value, digits = 3) {
  if (!Number.isFinite(value)) return MISSING;
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  if (magnitude >= 1e6 || magnitude < 1e-3) return value.toExponential(digits - 1);
  const decimals = Math.max(0, digits - 1 - Math.floor(Math.log10(magnitude)));
  return value.toFixed(Math.min(decimals, 6));
}

/** A fixed number of decimals, for angles (29.7°) and ratios (0.21). */
export function formatFixed(value, decimals) {
  return Number.isFinite(value) ? value.toFixed(decimals) : MISSING;
}

export function formatPercent(fraction, decimals = 2) {
  return Number.isFinite(fraction) ? `${(fraction * 100).toFixed(decimals)}` : MISSING;
}

/** "2025-12-14 21:39:05" in the reader's time zone. */
export function formatTime(iso) {
  if (!iso) return MISSING;
  const date = new Date(iso);
  if (Number.isNaN(date.getTime())) return iso;
  const pad = (n) => String(n).padStart(2, "0");
  return (
    `${date.getFullYear()}-${pad(date.getMonth() + 1)}-${pad(date.getDate())} ` +
    `${pad(date.getHours())}:${pad(date.getMinutes())}:${pad(date.getSeconds())}`
  );
}

export function formatDuration(seconds) {
  if (!Number.isFinite(seconds)) return MISSING;
  if (seconds < 60) return `${seconds.toFixed(1)} s`;
  const minutes = Math.floor(seconds / 60);
  if (minutes < 60) return `${minutes} min ${Math.round(seconds - minutes * 60)} s`;
  return `${Math.floor(minutes / 60)} h ${minutes % 60} min`;
}

/** A number as a person writes it: up to `digits` significant digits, no padding zeros. */
export function formatCompact(value, digits = 4) {
  if (!Number.isFinite(value)) return MISSING;
  return String(Number(value.toPrecision(digits)));
}

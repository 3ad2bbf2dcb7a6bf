// A fitted micro–macro correlation drawn over the data it was fitted to: the law as a curve over
// the range it holds for, the sweep's measurements as points (calibration/correlations.hpp gives
// the forms). Pure: correlation + measurements → a plot description for lineChart.
//
//   peak_friction, residual_friction   φ = a + b φ_μ/(c + φ_μ)             against φ_μ
//   poisson                            ν = a + b φ_μ + c ln(σ_c/p_a)        against φ_μ, per σ_c
//   janbu_initial_modulus              E_i/p_a = K (σ_c/p_a)^n              against σ_c (log–log)
//   janbu_K, janbu_n                   K = a + b φ_μ, n = a − b ln(φ_μ + 1) against φ_μ
//   stiffness_scaling_*                E/E_p = A (σ_c/E_p)^m, one A per φ_μ (log–log)

export const ATMOSPHERIC_KPA = 101.325;
const CURVE_POINTS = 80;

const rangeOf = (correlation, name) => correlation.ranges?.find((r) => r.name === name);

function grid(min, max, { log = false } = {}) {
  const points = [];
  for (let k = 0; k <= CURVE_POINTS; k += 1) {
    const t = k / CURVE_POINTS;
    points.push(log ? min * (max / min) ** t : min + (max - min) * t);
  }
  return points;
}

// Every plot draws measurements as points and the fitted law over them as a line.
const pointSeries = (label, stage, x, y) => ({ label, role: "points", stage, x, y });
const lineSeries = (label, stage, x, y) => ({ label, role: "model", stage, x, y });

const okItems = (measurements) => (measurements ?? []).filter((m) => m.ok);

/** "φ_μ = 30°" → 30, from an equation or a parameter name; null when it names none. */
export function frictionNamed(text) {
  const match = /φ_μ = ([-+0-9.eE]+)°/.exec(text ?? "");
  return match ? Number(match[1]) : null;
}

/** "E_p = 800 MPa" → 800. */
export function modulusNamed(text) {
  const match = /E_p = ([-+0-9.eE]+) MPa/.exec(text ?? "");
  return match ? Number(match[1]) : null;
}

const close = (a, b) => Math.abs(a - b) <= 1e-3 * Math.max(Math.abs(a), Math.abs(b), 1e-9);

function frictionPlot(correlation, measurements, field, symbol) {
  const { a, b, c } = correlation.parameters;
  const range = rangeOf(correlation, "friction_deg");
  const items = okItems(measurements).filter((m) => Number.isFinite(m[field]));
  const xs = grid(range?.min ?? 0, range?.max ?? 90);
  return {
    xLabel: "interparticle friction φ_μ (°)",
    yLabel: `${symbol} (°)`,
    series: [
      pointSeries(
        "measured",
        0,
        items.map((m) => m.friction_deg),
        items.map((m) => m[field]),
      ),
      lineSeries(
        "fitted law",
        1,
        xs,
        xs.map((x) => a + (b * x) / (c + x)),
      ),
    ],
  };
}

function poissonPlot(correlation, measurements) {
  const { a, b = 0, c = 0 } = correlation.parameters;
  const range = rangeOf(correlation, "friction_deg");
  const items = okItems(measurements).filter((m) => Number.isFinite(m.poisson_ratio));
  const stresses = [...new Set(items.map((m) => m.confining_kPa))].sort((p, q) => p - q);
  const xs = grid(range?.min ?? 0, range?.max ?? 60);
  const series = [];
  stresses.forEach((stress, k) => {
    const mine = items.filter((m) => m.confining_kPa === stress);
    series.push(
      pointSeries(
        `σ_c = ${stress} kPa`,
        k,
        mine.map((m) => m.friction_deg),
        mine.map((m) => m.poisson_ratio),
      ),
      lineSeries(
        `fit at ${stress} kPa`,
        k,
        xs,
        xs.map((x) => a + b * x + c * Math.log(stress / ATMOSPHERIC_KPA)),
      ),
    );
  });
  return { xLabel: "interparticle friction φ_μ (°)", yLabel: "Poisson's ratio ν (–)", series };
}

function janbuPlot(correlation, measurements) {
  const { K, n } = correlation.parameters;
  const friction = frictionNamed(correlation.equation);
  const modulus = modulusNamed(correlation.equation);
  const range = rangeOf(correlation, "confining_kPa");
  const items = okItems(measurements).filter(
    (m) =>
      Number.isFinite(m.E_initial_MPa) &&
      (friction === null || close(m.friction_deg, friction)) &&
      (modulus === null || close(m.E_MPa, modulus)),
  );
  const xs = grid(range?.min ?? 10, range?.max ?? 1000, { log: true });
  return {
    xLabel: "confining stress σ_c (kPa, log)",
    yLabel: "E_initial (MPa, log)",
    xLog: true,
    yLog: true,
    series: [
      pointSeries(
        "measured",
        0,
        items.map((m) => m.confining_kPa),
        items.map((m) => m.E_initial_MPa),
      ),
      lineSeries(
        "Janbu's law",
        1,
        xs,
        xs.map((s) => (ATMOSPHERIC_KPA * K * (s / ATMOSPHERIC_KPA) ** n) / 1000),
      ),
    ],
  };
}

function janbuParameterPlot(correlation, janbuFits, which) {
  const { a, b } = correlation.parameters;
  const points = janbuFits
    .map((fit) => ({ friction: frictionNamed(fit.equation), value: fit.parameters?.[which] }))
    .filter((p) => Number.isFinite(p.friction) && Number.isFinite(p.value));
  const range = rangeOf(correlation, "friction_deg");
  const xs = grid(range?.min ?? 0, range?.max ?? 60);
  const law = which === "K" ? (x) => a + b * x : (x) => a - b * Math.log(x + 1);
  return {
    xLabel: "interparticle friction φ_μ (°)",
    yLabel: which === "K" ? "Janbu's modulus number K (–)" : "Janbu's exponent n (–)",
    series: [
      pointSeries(
        "Janbu fit per φ_μ",
        0,
        points.map((p) => p.friction),
        points.map((p) => p.value),
      ),
      lineSeries("fitted law", 1, xs, xs.map(law)),
    ],
  };
}

function scalingPlot(correlation, measurements) {
  const initial = correlation.name === "stiffness_scaling_initial";
  const field = initial ? "E_initial_MPa" : "E50_MPa";
  const m = correlation.parameters.m;
  const items = okItems(measurements).filter((one) => Number.isFinite(one[field]) && one.E_MPa > 0);
  const groups = Object.entries(correlation.parameters)
    .filter(([name]) => name.startsWith("A("))
    .map(([name, A]) => ({ name, A, friction: frictionNamed(name) }));
  const ratios = items.map((one) => one.confining_kPa / 1000 / one.E_MPa);
  const low = Math.min(...ratios);
  const high = Math.max(...ratios);
  const xs = Number.isFinite(low) && high > low ? grid(low, high, { log: true }) : [];
  const series = [];
  groups.forEach((group, k) => {
    const mine = items.filter(
      (one) => group.friction === null || close(one.friction_deg, group.friction),
    );
    series.push(
      pointSeries(
        `φ_μ = ${group.friction ?? "?"}°`,
        k,
        mine.map((one) => one.confining_kPa / 1000 / one.E_MPa),
        mine.map((one) => one[field] / one.E_MPa),
      ),
      lineSeries(
        `fit, φ_μ = ${group.friction ?? "?"}°`,
        k,
        xs,
        xs.map((x) => group.A * x ** m),
      ),
    );
  });
  return {
    xLabel: "σ_c / E_p (–, log)",
    yLabel: `${initial ? "E_initial" : "E50"} / E_p (–, log)`,
    xLog: true,
    yLog: true,
    series,
  };
}

/**
 * @param {object} correlation as GET /api/correlations gives it
 * @param {object[]} measurements GET /api/sweeps/<id>/measurements items
 * @param {object[]} all the sweep's correlations (Janbu's K and n are drawn over the per-φ_μ fits)
 * @returns {{xLabel, yLabel, xLog?, yLog?, series}|null} null for a correlation it cannot draw
 */
export function correlationPlot(correlation, measurements, all = []) {
  if (!correlation?.parameters) return null;
  switch (correlation.name) {
    case "peak_friction":
      return frictionPlot(correlation, measurements, "peak_friction_deg", "φ_peak");
    case "residual_friction":
      return frictionPlot(correlation, measurements, "residual_friction_deg", "φ_res");
    case "poisson":
      return poissonPlot(correlation, measurements);
    case "janbu_initial_modulus":
      return janbuPlot(correlation, measurements);
    case "janbu_K":
    case "janbu_n":
      return janbuParameterPlot(
        correlation,
        all.filter((c) => c.name === "janbu_initial_modulus"),
        correlation.name === "janbu_K" ? "K" : "n",
      );
    case "stiffness_scaling_initial":
    case "stiffness_scaling_secant50":
      return scalingPlot(correlation, measurements);
    default:
      return null;
  }
}

/** The range a correlation holds for, in words: "φ_μ 10–45°, σ_c 50–200 kPa". */
export function rangeText(correlation) {
  const names = {
    friction_deg: "φ_μ",
    confining_kPa: "σ_c",
    E_MPa: "E_p",
    poisson: "ν_p",
    rolling_resistance: "μ_r",
  };
  const units = { deg: "°", kPa: " kPa", MPa: " MPa", "": "" };
  return (correlation.ranges ?? [])
    .map((r) => `${names[r.name] ?? r.name} ${r.min}–${r.max}${units[r.unit] ?? ` ${r.unit}`}`)
    .join(", ");
}

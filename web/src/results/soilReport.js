// A soil report (POST /api/soil_reports) read for the page: its Hardening Soil parameters as
// table rows (mean ± standard error over the packings), and its fits drawn over the per-stress
// readings they were fitted to, each packing in its own colour so its scatter shows:
//   E50 against σ3 on log–log axes, each packing's points with its own fitted law
//     E50 = E50^ref ((c cos φ + σ3 sin φ) / (c cos φ + p_ref sin φ))^m  (c < 0 taken as 0, as
//     the report does), and the law of the mean parameters over them;
//   the Mohr circles of every packing's peak at every stress (σ1 = σ3 (1 + sin φ)/(1 − sin φ)
//     from the peak's friction angle) under the mean envelope τ = c' + σ tan φ'.
// Pure: report → rows and plot descriptions for charts/lineChart.js.

import { envelopeLine, mohrCircle } from "./mohrCoulomb.js";

const CURVE_POINTS = 60;
const rad = (deg) => (deg * Math.PI) / 180;
const finite = (value) => typeof value === "number" && Number.isFinite(value);

/** The parameters in the order an engineer reads them, with how the page writes each. */
export const SOIL_PARAMETERS = [
  { key: "E50_ref_MPa", symbol: "E50^ref" },
  { key: "m", symbol: "m" },
  { key: "E_oed_ref_MPa", symbol: "E_oed^ref" },
  { key: "E_ur_ref_MPa", symbol: "E_ur^ref" },
  { key: "m_ur", symbol: "m_ur" },
  { key: "nu_ur", symbol: "ν_ur" },
  { key: "phi_deg", symbol: "φ'" },
  { key: "phi_triaxial_deg", symbol: "φ' (triaxial equivalent)" },
  { key: "c_kPa", symbol: "c'" },
  { key: "psi_deg", symbol: "ψ" },
  { key: "R_f", symbol: "R_f" },
  { key: "K0_nc", symbol: "K0^nc" },
  { key: "K0_jaky", symbol: "K0 (Jáky, 1 − sin φ')" },
];

/** Rows {key, symbol, unit, mean, se, sd, packings, what} of the parameters the report has. */
export function parameterRows(report) {
  const parameters = report?.parameters ?? {};
  return SOIL_PARAMETERS.filter(({ key }) => parameters[key]).map(({ key, symbol }) => {
    const p = parameters[key];
    return {
      key,
      symbol,
      unit: p.unit ?? "",
      mean: p.mean ?? null,
      se: p.se ?? null,
      sd: p.sd ?? null,
      packings: p.packings ?? 0,
      what: p.what ?? "",
    };
  });
}

/** HS's stress law at σ3 (kPa), in the unit of refModulus; c < 0 is taken as 0. */
export function hardeningSoilModulus({ refModulus, m, phiDeg, cKPa, pRefKPa }, sigma3KPa) {
  const c = Math.max(cKPa ?? 0, 0);
  const s = Math.sin(rad(phiDeg));
  const k = c * Math.cos(rad(phiDeg));
  return refModulus * ((k + sigma3KPa * s) / (k + pRefKPa * s)) ** m;
}

function logGrid(min, max) {
  const xs = [];
  for (let k = 0; k <= CURVE_POINTS; k += 1) xs.push(min * (max / min) ** (k / CURVE_POINTS));
  return xs;
}

const mean = (report, key) => report?.parameters?.[key]?.mean;

/** E50 against σ3, log–log: each packing's points and fitted law, and the mean parameters' law. */
export function e50Plot(report) {
  const pRefKPa = report?.p_ref_kPa ?? 100;
  const packings = report?.packings ?? [];
  const stresses = packings.flatMap((p) => (p.stresses ?? []).map((s) => s.confining_kPa));
  const series = [];
  if (stresses.length) {
    const xs = logGrid(Math.min(...stresses) / 1.2, Math.max(...stresses) * 1.2);
    packings.forEach((packing, index) => {
      const points = (packing.stresses ?? []).filter((s) => finite(s.E50_MPa) && s.E50_MPa > 0);
      if (points.length === 0) return;
      series.push({
        label: `seed ${packing.seed}`,
        role: "points",
        stage: index,
        x: points.map((s) => s.confining_kPa),
        y: points.map((s) => s.E50_MPa),
      });
      const law = packing.E50_law;
      const envelope = packing.envelope ?? {};
      if (law?.ok && finite(law.ref_MPa) && finite(law.m) && finite(envelope.phi_deg)) {
        const fit = {
          refModulus: law.ref_MPa,
          m: law.m,
          phiDeg: envelope.phi_deg,
          cKPa: envelope.c_kPa,
          pRefKPa,
        };
        series.push({
          label: `seed ${packing.seed}, fitted`,
          role: "model",
          stage: index,
          x: xs,
          y: xs.map((x) => hardeningSoilModulus(fit, x)),
        });
      }
    });
    const meanFit = {
      refModulus: mean(report, "E50_ref_MPa"),
      m: mean(report, "m"),
      phiDeg: mean(report, "phi_deg"),
      cKPa: mean(report, "c_kPa"),
      pRefKPa,
    };
    if ([meanFit.refModulus, meanFit.m, meanFit.phiDeg].every(finite))
      series.push({
        label: "mean parameters",
        role: "envelope",
        x: xs,
        y: xs.map((x) => hardeningSoilModulus(meanFit, x)),
      });
  }
  return {
    id: "soil-e50",
    title: "E50 against σ3 (log–log): each packing's fit, and the law of the mean parameters",
    xLabel: "σ3 (kPa)",
    yLabel: "E50 (MPa)",
    xLog: true,
    yLog: true,
    series,
  };
}

/** Mohr circles of every packing's peak, under the envelope of the mean φ' and c'. */
export function envelopePlot(report) {
  const series = [];
  let sigmaMax = 0;
  (report?.packings ?? []).forEach((packing, index) => {
    for (const stress of packing.stresses ?? []) {
      if (!finite(stress.peak_friction_deg) || !finite(stress.confining_kPa)) continue;
      const s = Math.sin(rad(stress.peak_friction_deg));
      const sigma3 = stress.confining_kPa;
      const sigma1 = (sigma3 * (1 + s)) / (1 - s);
      sigmaMax = Math.max(sigmaMax, sigma1);
      series.push({
        label: `seed ${packing.seed}, σ3 = ${sigma3} kPa`,
        role: "circle",
        stage: index,
        ...mohrCircle(sigma3, sigma1),
      });
    }
  });
  const line = envelopeLine(
    { friction_angle_deg: mean(report, "phi_deg"), cohesion_kPa: mean(report, "c_kPa") },
    sigmaMax * 1.05,
  );
  if (series.length && line)
    series.push({ label: "envelope (mean φ', c')", role: "envelope", ...line });
  return {
    id: "soil-envelope",
    title: "Mohr–Coulomb envelope of the peaks: every packing's circles",
    xLabel: "σ (kPa)",
    yLabel: "τ (kPa)",
    equalAspect: true,
    series,
  };
}

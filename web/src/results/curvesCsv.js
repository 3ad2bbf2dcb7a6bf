// A result's curves as CSV, for a spreadsheet: a shear result gives one row per recorded point
// with its confining stress in the first column; an oedometer result one row per stage.

const SHEAR_COLUMNS = [
  "axial_strain",
  "lateral_strain",
  "volumetric_strain",
  "sigma1_kPa",
  "sigma3_kPa",
  "q_kPa",
  "porosity",
  "coordination_number",
  "unbalanced_force",
  "inertial_number",
];

function cell(value) {
  if (value === null || value === undefined) return "";
  if (typeof value === "number") return Number.isFinite(value) ? String(value) : "";
  const text = String(value);
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function toCsv(header, rows) {
  return [header, ...rows].map((row) => row.map(cell).join(",")).join("\n") + "\n";
}

function shearCsv(stages) {
  const keys = [...SHEAR_COLUMNS];
  for (const stage of stages)
    for (const key of Object.keys(stage.curve ?? {})) if (!keys.includes(key)) keys.push(key);
  const rows = [];
  for (const stage of stages) {
    const curve = stage.curve ?? {};
    const length = curve.axial_strain?.length ?? 0;
    for (let k = 0; k < length; k += 1)
      rows.push([stage.confining_kPa, ...keys.map((key) => curve[key]?.[k])]);
  }
  return toCsv(["confining_kPa", ...keys], rows);
}

function oedometerCsv(stages) {
  const keys = [];
  for (const stage of stages)
    for (const [key, value] of Object.entries(stage))
      if (!keys.includes(key) && (value === null || typeof value !== "object")) keys.push(key);
  const rows = stages.map((stage, k) => [k + 1, ...keys.map((key) => stage[key])]);
  return toCsv(["stage", ...keys], rows);
}

/** The CSV text of a result's curves, or null when it has none; test: the run's kind. */
export function curvesCsv(result, test = result?.test) {
  const stages = result?.stages ?? [];
  if (stages.length === 0) return null;
  return test === "oedometer" ? oedometerCsv(stages) : shearCsv(stages);
}

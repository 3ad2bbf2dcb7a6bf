// A result's curves as CSV, for a spreadsheet: a shear result gives one row per recorded point
// with its confining stress in the first column; an oedometer result one row per stage. The
// columns are the contract's (CurveColumns), in its order, so the page's CSV and the one
// `graincal run` writes agree; a column a result has beyond them follows, in the result's order.

import { curveColumns } from "../contract/curveColumns.js";
import { SCHEMAS } from "../contract/openapi.js";

function columnsOf(declared, records) {
  const keys = [...(declared ?? [])];
  for (const record of records) for (const key of record) if (!keys.includes(key)) keys.push(key);
  return keys;
}

function cell(value) {
  if (value === null || value === undefined) return "";
  if (typeof value === "number") return Number.isFinite(value) ? String(value) : "";
  const text = String(value);
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function toCsv(header, rows) {
  return [header, ...rows].map((row) => row.map(cell).join(",")).join("\n") + "\n";
}

function shearCsv(stages, schemas) {
  const keys = columnsOf(
    curveColumns("shear", schemas),
    stages.map((stage) => Object.keys(stage.curve ?? {})),
  );
  const rows = [];
  for (const stage of stages) {
    const curve = stage.curve ?? {};
    const length = curve.axial_strain?.length ?? 0;
    for (let k = 0; k < length; k += 1)
      rows.push([stage.confining_kPa, ...keys.map((key) => curve[key]?.[k])]);
  }
  return toCsv(["confining_kPa", ...keys], rows);
}

function oedometerCsv(stages, schemas) {
  const scalars = (stage) =>
    Object.entries(stage)
      .filter(([, value]) => value === null || typeof value !== "object")
      .map(([key]) => key);
  const keys = columnsOf(curveColumns("oedometer", schemas), stages.map(scalars));
  const rows = stages.map((stage, k) => [k + 1, ...keys.map((key) => stage[key])]);
  return toCsv(["stage", ...keys], rows);
}

/** The CSV text of a result's curves, or null when it has none; test: the run's kind. */
export function curvesCsv(result, test = result?.test, schemas = SCHEMAS) {
  const stages = result?.stages ?? [];
  if (stages.length === 0) return null;
  return test === "oedometer" ? oedometerCsv(stages, schemas) : shearCsv(stages, schemas);
}

// The sweep form's fields and its request (service/src/sweep_spec.cpp): a lab spec (biaxial or
// triaxial, the sample, the confining stresses, the strain) and a design over φ_μ and E_p, a
// grid of listed values or a Latin hypercube of `runs` points between bounds. Pure.

import { setAt } from "../spec/jsonPointer.js";
import { parseNumber, parseNumberList } from "../spec/numberParsing.js";

/** kind: number | integer | list | pair | choice; only: the design kind a field belongs to. */
export const SWEEP_FIELDS = [
  {
    pointer: "/design/kind",
    label: "Design",
    kind: "choice",
    options: [
      ["grid", "Grid of listed values"],
      ["lhs", "Latin hypercube between bounds"],
    ],
    default: "grid",
  },
  {
    pointer: "/design/friction_deg",
    label: "Interparticle friction φ_μ",
    unit: "°, values",
    kind: "list",
    default: "10, 20, 30, 45",
    only: "grid",
  },
  {
    pointer: "/design/E_MPa",
    label: "Particle modulus E_p",
    unit: "MPa, values",
    kind: "list",
    default: "800",
    only: "grid",
  },
  {
    pointer: "/design/friction_deg",
    label: "Interparticle friction φ_μ",
    unit: "°, lower, upper",
    kind: "pair",
    default: "5, 60",
    only: "lhs",
  },
  {
    pointer: "/design/E_MPa",
    label: "Particle modulus E_p",
    unit: "MPa, lower, upper",
    kind: "pair",
    default: "200, 20000",
    only: "lhs",
  },
  {
    pointer: "/design/runs",
    label: "Points",
    unit: "runs",
    kind: "integer",
    default: "12",
    only: "lhs",
  },
  {
    pointer: "/design/seed",
    label: "Design seed",
    unit: "–",
    kind: "integer",
    default: "7",
    only: "lhs",
  },
  {
    pointer: "/design/seeds",
    label: "Packings (seeds)",
    unit: "values",
    kind: "list",
    default: "1",
  },
  {
    pointer: "/test",
    label: "Test",
    kind: "choice",
    options: [
      ["biaxial", "Biaxial (plane strain)"],
      ["triaxial", "Triaxial (3D)"],
    ],
    default: "biaxial",
  },
  {
    pointer: "/confining_kPa",
    label: "Confining stresses σ_c",
    unit: "kPa",
    kind: "list",
    default: "50, 100, 200",
  },
  {
    pointer: "/axial_strain_max",
    label: "Axial strain at the end",
    unit: "–, fraction",
    kind: "number",
    default: "0.1",
  },
  { pointer: "/sample/width_mm", label: "Width", unit: "mm", kind: "number", default: "20" },
  { pointer: "/sample/height_mm", label: "Height", unit: "mm", kind: "number", default: "40" },
  { pointer: "/sample/porosity", label: "Porosity n", unit: "–", kind: "number", default: "0.18" },
];

export const fieldKey = (field) => `${field.only ?? "any"}:${field.pointer}`;

export const sweepFieldsFor = (designKind) =>
  SWEEP_FIELDS.filter((field) => !field.only || field.only === designKind);

export function defaultSweepValues() {
  const values = {};
  for (const field of SWEEP_FIELDS) values[fieldKey(field)] = field.default;
  return values;
}

function read(field, text, errors) {
  if (field.kind === "choice") return { value: text };
  if (field.kind === "list" || field.kind === "pair") {
    const parsed = parseNumberList(text);
    if (parsed.error) {
      errors.push({ pointer: `${field.pointer}/${parsed.index}`, message: parsed.error });
      return {};
    }
    if (parsed.values.length === 0 || (field.kind === "pair" && parsed.values.length !== 2)) {
      errors.push({
        pointer: field.pointer,
        message:
          field.kind === "pair" ? "needs two values: lower, upper" : "needs at least one value",
      });
      return {};
    }
    return { value: parsed.values };
  }
  const value = parseNumber(text);
  if (value === null) return {};
  if (!Number.isFinite(value)) {
    errors.push({ pointer: field.pointer, message: `"${String(text).trim()}" is not a number` });
    return {};
  }
  if (field.kind === "integer" && !Number.isInteger(value)) {
    errors.push({ pointer: field.pointer, message: "must be a whole number" });
    return {};
  }
  return { value };
}

/** {request, errors, runs}: runs is how many DEM runs the design asks for. */
export function buildSweepRequest(values) {
  const kind = values[fieldKey(SWEEP_FIELDS[0])];
  const request = {};
  const errors = [];
  for (const field of sweepFieldsFor(kind)) {
    const got = read(field, values[fieldKey(field)], errors);
    if ("value" in got) setAt(request, field.pointer, got.value);
  }
  const design = request.design ?? {};
  const points =
    kind === "lhs"
      ? (design.runs ?? 20)
      : (design.friction_deg?.length ?? 1) * (design.E_MPa?.length ?? 1);
  const runs = points * (design.seeds?.length ?? 1) * (request.confining_kPa?.length ?? 1);
  return { request, errors, runs };
}

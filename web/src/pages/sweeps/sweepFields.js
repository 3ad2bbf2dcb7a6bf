// How the sweep request's fields read on the page, and the request they make: a lab spec
// (biaxial or triaxial, the sample, the confining stresses, the strain) and a design over φ_μ
// and E_p, a grid of listed values or a Latin hypercube of `runs` points between bounds. What
// each field is (type, default, bounds, unit) is the contract's SweepRequest; the design's kind
// picks its variant. Pure.

import { SCHEMAS } from "../../contract/openapi.js";
import { requestFieldSchema } from "../../contract/requestSchema.js";
import { resolveFields } from "../../forms/fields.js";
import {
  buildRequest,
  followStartingValues,
  startingValues,
  withFieldSetChange,
  withFieldTexts,
} from "../../forms/requestBuilder.js";

// A grid lists values and a Latin hypercube takes bounds of the same parameter: each keeps its
// own text (key), so switching the design back finds what was typed.
const design = (kind, name, label, extra = {}) => ({
  pointer: `/design/${name}`,
  key: `${kind}:/design/${name}`,
  only: kind,
  label,
  ...extra,
});

export const SWEEP_ENTRIES = [
  {
    pointer: "/design/kind",
    label: "Design",
    labels: { grid: "Grid of listed values", lhs: "Latin hypercube between bounds" },
  },
  design("grid", "friction_deg", "Interparticle friction φ_μ, values"),
  design("grid", "E_MPa", "Particle modulus E_p, values"),
  design("lhs", "friction_deg", "Interparticle friction φ_μ, lower, upper", { kind: "pair" }),
  design("lhs", "E_MPa", "Particle modulus E_p, lower, upper", { kind: "pair" }),
  design("lhs", "runs", "Points"),
  design("lhs", "seed", "Design seed"),
  { pointer: "/design/seeds", label: "Packings (seeds)" },
  {
    pointer: "/test",
    label: "Test",
    labels: { biaxial: "Biaxial (plane strain)", triaxial: "Triaxial (3D)" },
  },
  { pointer: "/confining_kPa", label: "Confining stresses σ_c" },
  { pointer: "/axial_strain_max", label: "Axial strain at the end", unitNote: "fraction" },
  { pointer: "/sample/width_mm", label: "Width" },
  { pointer: "/sample/height_mm", label: "Height" },
  { pointer: "/sample/relative_density", label: "Relative density D_r" },
  { pointer: "/sample/porosity", label: "Porosity n (instead of D_r)" },
].map((entry) => ({ group: "design", ...entry }));

export const SWEEP_GROUPS = [{ id: "design", title: "Design and test" }];

const KIND_KEY = "/design/kind";

/** The sweep form's fields for a design kind and a test. */
export function sweepFieldsFor(kind, test, schemas = SCHEMAS) {
  const selection = { "/design/kind": kind, "/test": test };
  const entries = SWEEP_ENTRIES.filter((entry) => !entry.only || entry.only === kind);
  return resolveFields(entries, (pointer) =>
    requestFieldSchema("SweepRequest", pointer, selection, schemas),
  );
}

const fieldsOf = (values, schemas) =>
  sweepFieldsFor(values.fields[KIND_KEY], values.fields["/test"], schemas);

/** Both designs' fields at their starting values, the grid shown first. */
export function defaultSweepValues(schemas = SCHEMAS) {
  const grid = startingValues(sweepFieldsFor("grid", "biaxial", schemas));
  const values = followStartingValues(grid, [], sweepFieldsFor("lhs", "biaxial", schemas));
  return withFieldTexts(values, { [KIND_KEY]: "grid", "/test": "biaxial" });
}

/** The values after an edit: switching the design kind or the test re-starts the fields the
 * user left alone. */
export function withSweepEdit(before, key, value, schemas = SCHEMAS) {
  const changes = { [key]: value };
  if (key !== KIND_KEY && key !== "/test") return withFieldTexts(before, changes);
  return withFieldSetChange(before, changes, (values) => fieldsOf(values, schemas));
}

/** {request, errors, runs}: runs is how many DEM runs the design asks for. */
export function buildSweepRequest(values, schemas = SCHEMAS) {
  const kind = values.fields[KIND_KEY];
  const { request, errors } = buildRequest(fieldsOf(values, schemas), values);
  const chosen = request.design ?? {};
  const points =
    kind === "lhs"
      ? (chosen.runs ?? 20)
      : (chosen.friction_deg?.length ?? 1) * (chosen.E_MPa?.length ?? 1);
  const runs = points * (chosen.seeds?.length ?? 1) * (request.confining_kPa?.length ?? 1);
  return { request, errors, runs };
}

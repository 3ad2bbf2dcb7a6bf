// The fields of a lab spec that the form offers, one entry each, named by their JSON pointer in
// the spec. What a field is (which tests and modes have it, its default, its choices) is the
// server's: it comes from the OpenAPI document's LabSpec (labSpecSchema.js). What is kept here
// is how the page shows it: the group, the label, the unit as written for people, a hint, the
// labels of the choices. The form renders from this table, the spec builder reads values
// through it and the server's error pointers land on the same names.

import { fieldSchema, modesOf } from "./labSpecSchema.js";

const serverDefault = (pointer, test) => fieldSchema(pointer, test, modesOf(test)[0]).default;

/** The study's grading (its Table 3.2), as the server's default: [diameter mm, % passing]. */
export const STUDY_GRADING = Object.freeze(
  serverDefault("/sample/grading/diameters_mm", "biaxial").map((d, k) =>
    Object.freeze([d, serverDefault("/sample/grading/passing_percent", "biaxial")[k]]),
  ),
);

/** The study's oedometer stages, as the server's default: 1 kPa doubling up to 32768 kPa. */
export const STUDY_OEDOMETER_STAGES_KPA = Object.freeze(serverDefault("/stages_kPa", "oedometer"));

/** A test's mode: the one asked for where the test runs in it, else the test's default. */
export function modeOf(test, askedMode) {
  const modes = modesOf(test);
  return modes.includes(askedMode) ? askedMode : modes[0];
}

/**
 * kind: choice | number | integer | numberList | boolean | toggle (an object sent only when on,
 *   null when off, filled by the fields whose enabledBy names it).
 * optional: a blank entry is sent as null (the server then derives the value).
 * labels: how the choices read; a choice the server adds and the page has no label for shows
 *   as its name.
 * suggested: what a field the server requires (no default) starts with when it is enabled.
 */
export const SPEC_FIELDS = [
  {
    pointer: "/test",
    group: "test",
    label: "Test",
    kind: "choice",
    first: "biaxial",
    labels: {
      biaxial: "Biaxial (plane strain)",
      triaxial: "Triaxial (3D)",
      oedometer: "Oedometer",
    },
  },
  {
    pointer: "/mode",
    group: "test",
    label: "Mode",
    kind: "choice",
    labels: {
      plane_strain: "Plane strain",
      "3d": "3D",
    },
  },

  {
    pointer: "/material/friction_deg",
    group: "material",
    label: "Friction angle φμ",
    unit: "°",
    kind: "number",
  },
  {
    pointer: "/material/E_MPa",
    group: "material",
    label: "Young's modulus Eₚ",
    unit: "MPa",
    kind: "number",
  },
  {
    pointer: "/material/poisson",
    group: "material",
    label: "Poisson's ratio νₚ",
    unit: "–",
    kind: "number",
  },
  {
    pointer: "/material/density_kg_m3",
    group: "material",
    label: "Density ρ",
    unit: "kg/m³",
    kind: "number",
  },
  {
    pointer: "/material/restitution_normal",
    group: "material",
    label: "Restitution eₙ",
    unit: "–",
    kind: "number",
  },
  {
    pointer: "/material/restitution_tangential",
    group: "material",
    label: "Restitution eₜ",
    unit: "–",
    kind: "number",
  },
  {
    pointer: "/material/rolling_resistance",
    group: "material",
    label: "Rolling resistance μᵣ",
    unit: "–",
    kind: "number",
  },

  {
    pointer: "/walls/stiffness_factor",
    group: "walls",
    label: "Wall stiffness factor",
    unit: "× Eₚ",
    kind: "number",
  },
  {
    pointer: "/walls/friction_deg",
    group: "walls",
    label: "Wall friction",
    unit: "°",
    kind: "number",
    optional: true,
    hint: "blank: same as the grains",
  },

  {
    pointer: "/sample/width_mm",
    group: "sample",
    label: "Width",
    unit: "mm",
    kind: "number",
  },
  {
    pointer: "/sample/height_mm",
    group: "sample",
    label: "Height",
    unit: "mm",
    kind: "number",
  },
  {
    pointer: "/sample/depth_mm",
    group: "sample",
    label: "Depth",
    unit: "mm",
    kind: "number",
  },
  {
    pointer: "/sample/porosity",
    group: "sample",
    label: "Porosity n",
    unit: "–",
    kind: "number",
    hint: "plane strain: by area; 3D: by volume",
  },
  {
    pointer: "/sample/seed",
    group: "sample",
    label: "Seed",
    unit: "–",
    kind: "integer",
  },
  {
    pointer: "/sample/generation_friction_deg",
    group: "sample",
    label: "Friction while packing",
    unit: "°",
    kind: "number",
  },
  {
    pointer: "/sample/generation_stress_kPa",
    group: "sample",
    label: "Packing stress",
    unit: "kPa",
    kind: "number",
  },
  {
    pointer: "/sample/grading/kind",
    group: "grading",
    label: "Grading kind",
    kind: "choice",
    labels: {
      discrete: "Discrete sizes",
      continuous: "Continuous",
    },
    hint: "discrete: only the listed diameters; continuous: any between them",
  },

  {
    pointer: "/confining_kPa",
    group: "shear",
    label: "Confining stresses σ₃",
    unit: "kPa",
    kind: "numberList",
    hint: "one test each; the study used 1, 5, 10, 50, 100, 500",
  },
  {
    pointer: "/axial_strain_max",
    group: "shear",
    label: "Final axial strain ε₁",
    unit: "fraction, 0.25 = 25 %",
    kind: "number",
  },
  {
    pointer: "/inertial_number_max",
    group: "shear",
    label: "Max inertial number I",
    unit: "–",
    kind: "number",
    hint: "sets the strain rate for quasi-static shearing",
  },
  {
    pointer: "/strain_rate_per_s",
    group: "shear",
    label: "Strain rate",
    unit: "1/s",
    kind: "number",
    optional: true,
    hint: "blank: from the inertial number",
  },
  {
    pointer: "/kinetic_elastic_max",
    group: "shear",
    label: "Max kinetic/elastic energy ratio",
    unit: "–",
    kind: "number",
    optional: true,
    hint: "the rate slows while the grains' agitation is above it; blank: not watched",
  },
  {
    pointer: "/stress_drop_max",
    group: "shear",
    label: "Max drop of q between checks",
    unit: "fraction of σ₃",
    kind: "number",
    optional: true,
    hint: "the rate slows while q falls faster; blank: not watched",
  },
  {
    pointer: "/gravity",
    group: "shear",
    label: "Gravity",
    kind: "boolean",
  },

  {
    pointer: "/stages_kPa",
    group: "oedometer",
    label: "Vertical stress stages σᵥ",
    unit: "kPa",
    kind: "numberList",
  },
  {
    pointer: "/unload_reload",
    group: "oedometer",
    label: "Unload–reload loop",
    kind: "toggle",
  },
  {
    pointer: "/unload_reload/from_kPa",
    group: "oedometer",
    label: "Unload from",
    unit: "kPa",
    kind: "number",
    suggested: 512,
    enabledBy: "/unload_reload",
  },
  {
    pointer: "/unload_reload/to_kPa",
    group: "oedometer",
    label: "Unload to",
    unit: "kPa",
    kind: "number",
    suggested: 64,
    enabledBy: "/unload_reload",
  },

  {
    pointer: "/numerics/contact_law",
    group: "numerics",
    label: "Contact law",
    kind: "choice",
    labels: {
      hertz_mindlin: "Hertz–Mindlin",
      linear_spring_dashpot: "Linear spring–dashpot",
    },
  },
  {
    pointer: "/numerics/profile",
    group: "numerics",
    label: "Contact-law profile (the DEM code whose conventions to follow)",
    kind: "choice",
    labels: {
      graincal: "graincal",
      yade: "Yade",
      liggghts: "LIGGGHTS",
    },
  },
  {
    pointer: "/numerics/time_step_safety",
    group: "numerics",
    label: "Time step safety factor",
    unit: "–",
    kind: "number",
  },
  {
    pointer: "/numerics/unbalanced_force_max",
    group: "numerics",
    label: "Equilibrium: unbalanced force ≤",
    unit: "–",
    kind: "number",
  },
  {
    pointer: "/numerics/stress_tolerance",
    group: "numerics",
    label: "Stress tolerance",
    unit: "fraction",
    kind: "number",
  },
  {
    pointer: "/numerics/cundall_damping",
    group: "numerics",
    label: "Cundall damping λd",
    unit: "–",
    kind: "number",
  },
];

/**
 * The server's fields the form does not offer: a spec from the page leaves them to the server's
 * default. Every other field of the tests the page runs has an entry above (a unit test checks
 * both lists against the server's schema, so a field the server adds shows up there).
 */
export const LEFT_TO_THE_SERVER = Object.freeze([
  "/sample/packing_file",
  "/sample/thickness_mm",
  "/numerics/clip_attractive_normal_force",
  "/numerics/max_steps_per_stage",
  "/numerics/servo_inertial_number",
  "/record_every_strain",
  "/sample/porosity_tolerance",
  "/unload_reload_at_peak_fraction",
  "/slowest_rate_fraction",
]);

/** Grading cells are named like the spec's array elements, so error pointers reach them. */
export const GRADING_DIAMETER_POINTER = "/sample/grading/diameters_mm";
export const GRADING_PASSING_POINTER = "/sample/grading/passing_percent";

/** Whether the spec of this test in this mode has the field (the mode: where there is a choice). */
export function fieldApplies(field, test, mode) {
  if (field.pointer === "/mode") return modesOf(test).length > 1;
  return fieldSchema(field.pointer, test, mode) !== null;
}

/** The form's starting value of a field: the server's default (a toggle starts off). */
export function defaultFor(field, test, mode) {
  if (field.kind === "toggle") return false;
  if (field.suggested !== undefined) return field.suggested;
  if (field.pointer === "/test") return field.first;
  if (field.pointer === "/mode") return modesOf(test)[0];
  return fieldSchema(field.pointer, test, mode)?.default ?? null;
}

/** The choices of a field in this test and mode, as [value, label]. */
export function choicesOf(field, test, mode) {
  const values =
    field.pointer === "/test"
      ? Object.keys(field.labels)
      : field.pointer === "/mode"
        ? modesOf(test)
        : fieldSchema(field.pointer, test, mode).enum;
  return values.map((value) => [value, field.labels?.[value] ?? value]);
}

// The fields of a calibration request that the form offers, one entry each, named by their
// JSON pointer in the request (service/src/calibration_spec.cpp reads them; the README and
// examples/calibrate*.json show them). The test's sample and grains are a lab spec's, so their
// defaults come from the server's declaration of the lab spec (labSpecSchema.js); the targets,
// tolerances, bounds and budget are written here with the server's defaults until the server
// declares the calibration request the same way, and this module is the one place that will
// read that instead.

import { components } from "../../../contract/openapi.json";
import { fieldSchema } from "../spec/labSpecSchema.js";

// The targets as the OpenAPI document declares them: a definition the server takes is offered,
// with the choices it declares, and one it does not know is never sent.
const DECLARED_TARGETS =
  components.schemas.CalibrationRequest?.properties?.targets?.properties ?? {};

/** The declared choices of a target field, or null when the server does not declare it. */
export function declaredChoices(name, declared = DECLARED_TARGETS) {
  const values = declared[name]?.enum;
  return Array.isArray(values) && values.length > 0 ? values : null;
}

const DEFINITION_LABELS = {
  measured_peak: "measured peak: the largest q recorded",
  fitted_peak: "fitted peak: of the study's deviator model",
  residual: "residual: at the largest strain",
  E50: "E50: secant at half the peak deviator",
  initial: "initial: tangent (slope) at the origin",
  E_ur: "E_ur: unload–reload",
  secant50: "secant at half the peak deviator",
  unload_reload: "unload–reload",
};

// A choice among the declared definitions, labelled; null (left out of the form) when the server
// does not declare the field.
function definitionField(name, field) {
  const values = declaredChoices(name);
  if (!values) return null;
  return {
    ...field,
    pointer: `/targets/${name}`,
    group: "targets",
    kind: "choice",
    options: values.map((value) => [value, DEFINITION_LABELS[value] ?? value]),
    default: DECLARED_TARGETS[name]?.default ?? values[0],
  };
}

/** Peak friction above which smooth spheres in plane strain need rolling resistance (SPEC §1). */
export const SMOOTH_SPHERE_FRICTION_LIMIT_DEG = 42;

// A lab spec field's default as the server declares it, for plane strain (the biaxial test)
// and 3D (the triaxial test); null where the mode has no such field.
const labDefault = (pointer) => ({
  plane_strain: fieldSchema(pointer, "biaxial", "plane_strain")?.default ?? null,
  "3d": fieldSchema(pointer, "triaxial", "3d")?.default ?? null,
});

/**
 * kind: number | integer | pair (two numbers, [lower, upper]) | choice.
 * optional: a blank entry is left out of the request (the target is not asked, or the server
 *   picks the value). default: a value, or {plane_strain, 3d} where the test's mode changes it.
 */
export const CALIBRATION_FIELDS = [
  {
    pointer: "/targets/friction_deg",
    group: "targets",
    label: "Peak friction angle φ_peak",
    unit: "°",
    kind: "number",
    optional: true,
    default: 32,
    hint: "from the fitted peak of q–ε₁ (leave blank not to target it)",
  },
  definitionField("friction_definition", { label: "Friction definition" }),
  {
    pointer: "/targets/residual_friction_deg",
    group: "targets",
    label: "Residual friction angle φ_res",
    unit: "°",
    kind: "number",
    optional: true,
    default: null,
    hint: "at the largest strain; asking for it shears to 25 %",
  },
  {
    pointer: "/targets/E_MPa",
    group: "targets",
    label: "Young's modulus E",
    unit: "MPa",
    kind: "number",
    optional: true,
    default: 20,
    hint: "the soil's E (plane strain converted), at the reference confining stress",
  },
  definitionField("E_definition", { label: "E definition" }),
  {
    pointer: "/targets/reference_confining_kPa",
    group: "targets",
    label: "Reference confining stress σ_c",
    unit: "kPa",
    kind: "number",
    default: 100,
    hint: "every calibration run is sheared at this σ₃",
  },
  {
    pointer: "/targets/poisson",
    group: "targets",
    label: "Poisson's ratio ν",
    unit: "–",
    kind: "number",
    optional: true,
    default: 0.3,
    hint: "plane strain converted (below 0.5)",
  },
  definitionField("poisson_definition", { label: "ν definition" }),

  {
    pointer: "/tolerances/friction_deg",
    group: "tolerances",
    label: "Friction tolerance",
    unit: "± °",
    kind: "number",
    default: 1,
  },
  {
    pointer: "/tolerances/E_relative",
    group: "tolerances",
    label: "E tolerance",
    unit: "± fraction of E",
    kind: "number",
    default: 0.1,
    hint: "0.1 is ±10 %",
  },
  {
    pointer: "/tolerances/poisson",
    group: "tolerances",
    label: "ν tolerance",
    unit: "± –",
    kind: "number",
    default: 0.05,
  },
  {
    pointer: "/weights/friction",
    group: "weights",
    label: "Weight of friction",
    unit: "–",
    kind: "number",
    default: 1,
  },
  {
    pointer: "/weights/E",
    group: "weights",
    label: "Weight of E",
    unit: "–",
    kind: "number",
    default: 1,
  },
  {
    pointer: "/weights/poisson",
    group: "weights",
    label: "Weight of ν",
    unit: "–",
    kind: "number",
    default: 1,
    hint: "0 monitors a target without searching for it",
  },

  {
    pointer: "/bounds/friction_deg",
    group: "bounds",
    label: "Interparticle friction φ_μ",
    unit: "°, lower, upper",
    kind: "pair",
    default: [0, 89],
  },
  {
    pointer: "/bounds/E_MPa",
    group: "bounds",
    label: "Particle modulus E_p",
    unit: "MPa, lower, upper",
    kind: "pair",
    default: [10, 100000],
    hint: "searched in log space: orders of magnitude are fine",
  },
  {
    pointer: "/bounds/poisson",
    group: "bounds",
    label: "Particle Poisson's ratio ν_p",
    unit: "–, lower, upper",
    kind: "pair",
    default: [0.25, 0.25],
    hint: "equal bounds fix it",
  },
  {
    pointer: "/bounds/rolling_resistance",
    group: "bounds",
    label: "Rolling resistance μ_r",
    unit: "–, lower, upper",
    kind: "pair",
    default: [0, 0],
    hint:
      `smooth spheres in plane strain reach about ${SMOOTH_SPHERE_FRICTION_LIMIT_DEG}° of peak ` +
      "friction at most (the study): above that, open it, e.g. 0, 0.3",
  },

  {
    pointer: "/budget/max_runs",
    group: "budget",
    label: "DEM runs at most",
    unit: "runs",
    kind: "integer",
    default: 60,
    hint: "new runs; answers from the store are free",
  },
  {
    pointer: "/budget/max_minutes",
    group: "budget",
    label: "Time at most",
    unit: "min",
    kind: "number",
    default: 15,
  },
  {
    pointer: "/budget/replicates",
    group: "budget",
    label: "Replicate packings",
    unit: "packings",
    kind: "integer",
    default: 3,
    hint: "each verification runs on this many packings: its scatter",
  },

  {
    pointer: "/test",
    group: "sample",
    label: "Test",
    kind: "choice",
    options: [
      ["biaxial", "Biaxial (plane strain)"],
      ["triaxial", "Triaxial (3D)"],
    ],
    default: "biaxial",
  },
  {
    pointer: "/sample/width_mm",
    group: "sample",
    label: "Width",
    unit: "mm",
    kind: "number",
    default: labDefault("/sample/width_mm"),
  },
  {
    pointer: "/sample/height_mm",
    group: "sample",
    label: "Height",
    unit: "mm",
    kind: "number",
    default: labDefault("/sample/height_mm"),
  },
  {
    pointer: "/sample/depth_mm",
    group: "sample",
    label: "Depth",
    unit: "mm",
    kind: "number",
    default: labDefault("/sample/depth_mm"),
    modes: ["3d"],
  },
  {
    pointer: "/sample/porosity",
    group: "sample",
    label: "Porosity n",
    unit: "–",
    kind: "number",
    default: labDefault("/sample/porosity"),
    hint: "the study's 0.16 (plane strain)",
  },
  {
    pointer: "/axial_strain_max",
    group: "sample",
    label: "Axial strain at the end",
    unit: "–, fraction",
    kind: "number",
    optional: true,
    default: null,
    hint: "blank: 0.10, or 0.25 with a residual target",
  },
  {
    pointer: "/sample/grading/kind",
    group: "grading",
    label: "Grading kind",
    kind: "choice",
    options: [
      ["discrete", "Discrete: grains of the sieve sizes (the study)"],
      ["continuous", "Continuous between sieves"],
    ],
    default: labDefault("/sample/grading/kind"),
  },

  {
    pointer: "/material/density_kg_m3",
    group: "material",
    label: "Grain density ρ",
    unit: "kg/m³",
    kind: "number",
    default: labDefault("/material/density_kg_m3"),
  },
  {
    pointer: "/material/restitution_normal",
    group: "material",
    label: "Normal restitution e_n",
    unit: "–",
    kind: "number",
    default: labDefault("/material/restitution_normal"),
  },
  {
    pointer: "/material/restitution_tangential",
    group: "material",
    label: "Tangential restitution e_t",
    unit: "–",
    kind: "number",
    default: labDefault("/material/restitution_tangential"),
  },
].filter(Boolean);

/** The groups of the form, in order; `collapsed` ones start closed. */
export const CALIBRATION_GROUPS = [
  { id: "targets", title: "Targets: what the laboratory measured" },
  { id: "tolerances", title: "Tolerances" },
  { id: "weights", title: "Weights", collapsed: true },
  { id: "bounds", title: "Particle parameters searched (bounds)" },
  { id: "budget", title: "Budget" },
  { id: "sample", title: "Test and sample" },
  { id: "grading", title: "Grading" },
  { id: "material", title: "Grains (not varied)", collapsed: true },
];

export const modeOfTest = (test) => (test === "triaxial" ? "3d" : "plane_strain");

export function defaultOf(field, mode) {
  const value = field.default;
  if (value && typeof value === "object" && !Array.isArray(value)) return value[mode] ?? null;
  return value;
}

export const fieldApplies = (field, mode) => !field.modes || field.modes.includes(mode);

// How the calibration request's fields read on the page: their group, label, hint, the labels
// of their choices, in the form's order. What each field is (type, default, bounds, choices,
// unit) is the contract's CalibrationRequest (contract/requestSchema.js); its sample and grains
// are the LabSpec's of the request's test. Nothing here is a default, a range or a unit.

import { requestFieldSchema } from "../../contract/requestSchema.js";
import { SCHEMAS } from "../../contract/openapi.js";
import { resolveFields } from "../../forms/fields.js";

/**
 * Peak friction above which smooth grains in plane strain need rolling resistance: a dense
 * sample (D_r 0.9) of smooth discs peaks at about 30° however rough (graincal bench --scatter).
 */
export const SMOOTH_SPHERE_FRICTION_LIMIT_DEG = 30;

/** The targets a calibration may ask for: it needs at least one. */
export const TARGETS = [
  "friction_deg",
  "residual_friction_deg",
  "E_MPa",
  "poisson",
  "psi_deg",
  "m",
  "E_oed_MPa",
];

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

// A definition the server does not declare is not offered (and so never sent).
const definition = (name, label) => ({
  pointer: `/targets/${name}`,
  group: "targets",
  label,
  labels: DEFINITION_LABELS,
});

export const CALIBRATION_ENTRIES = [
  {
    pointer: "/targets/friction_deg",
    group: "targets",
    label: "Peak friction angle φ_peak",
    hint: "from the fitted peak of q–ε₁ (leave blank not to target it)",
  },
  definition("friction_definition", "Friction definition"),
  {
    pointer: "/targets/residual_friction_deg",
    group: "targets",
    label: "Residual friction angle φ_res",
    hint: "at the largest strain; asking for it shears to 25 %",
  },
  {
    pointer: "/targets/E_MPa",
    group: "targets",
    label: "Young's modulus E",
    hint: "the soil's E (plane strain converted), at the reference confining stress",
  },
  definition("E_definition", "E definition"),
  {
    pointer: "/targets/reference_confining_kPa",
    group: "targets",
    label: "Reference confining stress σ_c",
    hint: "every calibration run is sheared at this σ₃",
  },
  {
    pointer: "/targets/m",
    group: "targets",
    label: "Stress exponent m of E50",
    hint: "Hardening Soil's E50 = E50^ref (σ₃/p_ref)^m, with E (E50) as E50^ref at the reference stress as p_ref; each run is also sheared at the second stress",
  },
  {
    pointer: "/targets/second_confining_kPa",
    group: "targets",
    label: "Second confining stress σ₂ (for m)",
    hint: "blank: 4 × the reference stress",
  },
  {
    pointer: "/targets/E_oed_MPa",
    group: "targets",
    label: "Oedometer modulus E_oed^ref",
    hint: "Hardening Soil's tangent at σ₁ = the reference stress on primary loading; each run also gets an oedometer on its packing",
  },
  {
    pointer: "/targets/poisson",
    group: "targets",
    label: "Poisson's ratio ν",
    hint: "plane strain converted (below 0.5)",
  },
  definition("poisson_definition", "ν definition"),
  {
    pointer: "/targets/psi_deg",
    group: "targets",
    label: "Dilatancy angle ψ",
    hint: "at the peak dilatancy rate of the volumetric curve, at the reference stress",
  },

  { pointer: "/tolerances/friction_deg", group: "tolerances", label: "Friction tolerance ±" },
  {
    pointer: "/tolerances/E_relative",
    group: "tolerances",
    label: "E tolerance ±",
    unitNote: "fraction of E",
    hint: "0.1 is ±10 %",
  },
  { pointer: "/tolerances/poisson", group: "tolerances", label: "ν tolerance ±" },
  { pointer: "/tolerances/psi_deg", group: "tolerances", label: "ψ tolerance ±" },
  { pointer: "/tolerances/m", group: "tolerances", label: "m tolerance ±" },
  {
    pointer: "/tolerances/E_oed_relative",
    group: "tolerances",
    label: "E_oed tolerance ±",
    unitNote: "fraction of E_oed",
  },
  { pointer: "/weights/friction", group: "weights", label: "Weight of friction" },
  { pointer: "/weights/E", group: "weights", label: "Weight of E" },
  { pointer: "/weights/m", group: "weights", label: "Weight of m" },
  { pointer: "/weights/E_oed", group: "weights", label: "Weight of E_oed" },
  {
    pointer: "/weights/poisson",
    group: "weights",
    label: "Weight of ν",
    hint: "0 monitors a target without searching for it",
  },
  { pointer: "/weights/psi", group: "weights", label: "Weight of ψ" },

  {
    pointer: "/bounds/friction_deg",
    group: "bounds",
    label: "Interparticle friction φ_μ, lower, upper",
    kind: "pair",
  },
  {
    pointer: "/bounds/E_MPa",
    group: "bounds",
    label: "Particle modulus E_p, lower, upper",
    kind: "pair",
    hint: "searched in log space: orders of magnitude are fine",
  },
  {
    pointer: "/bounds/poisson",
    group: "bounds",
    label: "Particle Poisson's ratio ν_p, lower, upper",
    kind: "pair",
    hint: "equal bounds fix it",
  },
  {
    pointer: "/bounds/rolling_resistance",
    group: "bounds",
    label: "Rolling resistance μ_r, lower, upper",
    kind: "pair",
    hint:
      `smooth discs at D_r 0.9 peak at about ${SMOOTH_SPHERE_FRICTION_LIMIT_DEG}° in plane ` +
      "strain however rough: above that, keep it open, e.g. 0, 0.3",
  },

  {
    pointer: "/budget/max_runs",
    group: "budget",
    label: "DEM runs at most",
    hint: "new runs; answers from the store are free",
  },
  { pointer: "/budget/max_minutes", group: "budget", label: "Time at most" },
  {
    pointer: "/budget/replicates",
    group: "budget",
    label: "Replicate packings",
    hint: "each verification runs on this many packings: its scatter",
  },

  {
    pointer: "/test",
    group: "sample",
    label: "Test",
    labels: { biaxial: "Biaxial (plane strain)", triaxial: "Triaxial (3D)" },
  },
  { pointer: "/sample/width_mm", group: "sample", label: "Width" },
  { pointer: "/sample/height_mm", group: "sample", label: "Height" },
  { pointer: "/sample/depth_mm", group: "sample", label: "Depth" },
  {
    pointer: "/sample/relative_density",
    group: "sample",
    label: "Relative density D_r",
    hint: "0 loosest – 1 densest, measured on each packing; blank it to give a porosity",
  },
  {
    pointer: "/sample/porosity",
    group: "sample",
    label: "Porosity n",
    hint: "instead of D_r: what packs depends on the sample size and seed",
  },
  {
    pointer: "/axial_strain_max",
    group: "sample",
    label: "Axial strain at the end",
    unitNote: "fraction",
    hint: "blank: 0.10, or 0.25 with a residual target",
  },
  {
    pointer: "/sample/grading/kind",
    group: "grading",
    label: "Grading kind",
    labels: {
      discrete: "Discrete: grains of the sieve sizes (the study)",
      continuous: "Continuous between sieves",
    },
  },

  { pointer: "/material/density_kg_m3", group: "material", label: "Grain density ρ" },
  { pointer: "/material/restitution_normal", group: "material", label: "Normal restitution e_n" },
  {
    pointer: "/material/restitution_tangential",
    group: "material",
    label: "Tangential restitution e_t",
  },
];

/** The groups of the form, in order; `collapsed` ones start closed. */
export const CALIBRATION_GROUPS = [
  { id: "targets", title: "Targets: what the laboratory measured" },
  { id: "tolerances", title: "Tolerances" },
  { id: "weights", title: "Weights", collapsed: true },
  { id: "bounds", title: "Particle parameters searched (bounds)" },
  { id: "budget", title: "Budget" },
  { id: "sample", title: "Test and sample" },
  { id: "grading", title: "Grading", grading: true },
  { id: "material", title: "Grains (not varied)", collapsed: true },
];

/** The calibration form's fields for a test, as the contract declares them. */
export function calibrationFieldsFor(test, schemas = SCHEMAS) {
  return resolveFields(CALIBRATION_ENTRIES, (pointer) =>
    requestFieldSchema("CalibrationRequest", pointer, { "/test": test }, schemas),
  );
}

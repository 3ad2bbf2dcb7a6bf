// The fields of a lab spec that the form offers, one entry each, named by their JSON pointer in
// the spec. The form renders from this table, the spec builder reads values through it and the
// server's error pointers land on the same names, so one list keeps all three in step.
// Defaults are the study's (and the server's): the page pre-fills them so that what is sent is
// what is seen.

export const SHEAR_TESTS = ["biaxial", "triaxial"];

/** The study's grading (its Table 3.2): diameters in mm, cumulative % passing by mass. */
export const STUDY_GRADING = Object.freeze([
  [0.6, 0.1],
  [0.9, 7.3],
  [1.2, 41.3],
  [1.5, 76.8],
  [1.8, 93.5],
  [2.1, 98.5],
  [2.4, 100],
]);

/** The study's oedometer stages: 1 kPa doubling up to 32768 kPa (16 stages). */
export const STUDY_OEDOMETER_STAGES_KPA = Object.freeze(
  Array.from({ length: 16 }, (_, k) => 2 ** k),
);

/** A test's mode is fixed by its kind except for the oedometer, which can run either. */
export function modeOf(test, oedometerMode) {
  if (test === "biaxial") return "plane_strain";
  if (test === "triaxial") return "3d";
  return oedometerMode === "3d" ? "3d" : "plane_strain";
}

const byMode = (planeStrain, threeD) => ({ plane_strain: planeStrain, "3d": threeD });

/**
 * kind: choice | number | integer | numberList | boolean | toggle (an object sent only when on,
 *   null when off, filled by the fields whose enabledBy names it).
 * optional: a blank entry is sent as null (the server then derives the value).
 * tests / modes: where the field exists; elsewhere the server refuses it, so it is not sent.
 * default: a value, or {plane_strain, 3d} where the sample's mode changes it.
 */
export const SPEC_FIELDS = [
  {
    pointer: "/test",
    group: "test",
    label: "Test",
    kind: "choice",
    options: [
      ["biaxial", "Biaxial (plane strain)"],
      ["triaxial", "Triaxial (3D)"],
      ["oedometer", "Oedometer"],
    ],
    default: "biaxial",
  },
  {
    pointer: "/mode",
    group: "test",
    label: "Mode",
    kind: "choice",
    options: [
      ["plane_strain", "Plane strain"],
      ["3d", "3D"],
    ],
    default: "plane_strain",
    tests: ["oedometer"],
  },

  {
    pointer: "/material/friction_deg",
    group: "material",
    label: "Friction angle φμ",
    unit: "°",
    kind: "number",
    default: 30,
  },
  {
    pointer: "/material/E_MPa",
    group: "material",
    label: "Young's modulus Eₚ",
    unit: "MPa",
    kind: "number",
    default: 800,
  },
  {
    pointer: "/material/poisson",
    group: "material",
    label: "Poisson's ratio νₚ",
    unit: "–",
    kind: "number",
    default: 0.25,
  },
  {
    pointer: "/material/density_kg_m3",
    group: "material",
    label: "Density ρ",
    unit: "kg/m³",
    kind: "number",
    default: 2600,
  },
  {
    pointer: "/material/restitution_normal",
    group: "material",
    label: "Restitution eₙ",
    unit: "–",
    kind: "number",
    default: 0.5,
  },
  {
    pointer: "/material/restitution_tangential",
    group: "material",
    label: "Restitution eₜ",
    unit: "–",
    kind: "number",
    default: 0.5,
  },
  {
    pointer: "/material/rolling_resistance",
    group: "material",
    label: "Rolling resistance μᵣ",
    unit: "–",
    kind: "number",
    default: 0,
  },

  {
    pointer: "/walls/stiffness_factor",
    group: "walls",
    label: "Wall stiffness factor",
    unit: "× Eₚ",
    kind: "number",
    default: 10,
  },
  {
    pointer: "/walls/friction_deg",
    group: "walls",
    label: "Wall friction",
    unit: "°",
    kind: "number",
    optional: true,
    default: null,
    hint: "blank: same as the grains",
  },

  {
    pointer: "/sample/width_mm",
    group: "sample",
    label: "Width",
    unit: "mm",
    kind: "number",
    default: byMode(50, 15),
  },
  {
    pointer: "/sample/height_mm",
    group: "sample",
    label: "Height",
    unit: "mm",
    kind: "number",
    default: byMode(100, 30),
  },
  {
    pointer: "/sample/depth_mm",
    group: "sample",
    label: "Depth",
    unit: "mm",
    kind: "number",
    default: 15,
    modes: ["3d"],
  },
  {
    pointer: "/sample/porosity",
    group: "sample",
    label: "Porosity n",
    unit: "–",
    kind: "number",
    default: byMode(0.16, 0.38),
    hint: "plane strain: by area; 3D: by volume",
  },
  {
    pointer: "/sample/seed",
    group: "sample",
    label: "Seed",
    unit: "–",
    kind: "integer",
    default: 1,
  },
  {
    pointer: "/sample/generation_friction_deg",
    group: "sample",
    label: "Friction while packing",
    unit: "°",
    kind: "number",
    default: 0,
  },
  {
    pointer: "/sample/generation_stress_kPa",
    group: "sample",
    label: "Packing stress",
    unit: "kPa",
    kind: "number",
    default: 1,
  },
  {
    pointer: "/sample/grading/kind",
    group: "grading",
    label: "Grading kind",
    kind: "choice",
    options: [
      ["discrete", "Discrete sizes"],
      ["continuous", "Continuous"],
    ],
    default: "discrete",
    hint: "discrete: only the listed diameters; continuous: any between them",
  },

  {
    pointer: "/confining_kPa",
    group: "shear",
    label: "Confining stresses σ₃",
    unit: "kPa",
    kind: "numberList",
    default: [100],
    tests: SHEAR_TESTS,
    hint: "one test each; the study used 1, 5, 10, 50, 100, 500",
  },
  {
    pointer: "/axial_strain_max",
    group: "shear",
    label: "Final axial strain ε₁",
    unit: "fraction, 0.25 = 25 %",
    kind: "number",
    default: 0.25,
    tests: SHEAR_TESTS,
  },
  {
    pointer: "/inertial_number_max",
    group: "shear",
    label: "Max inertial number I",
    unit: "–",
    kind: "number",
    default: 0.001,
    tests: SHEAR_TESTS,
    hint: "sets the strain rate for quasi-static shearing",
  },
  {
    pointer: "/strain_rate_per_s",
    group: "shear",
    label: "Strain rate",
    unit: "1/s",
    kind: "number",
    optional: true,
    default: null,
    tests: SHEAR_TESTS,
    hint: "blank: from the inertial number",
  },
  {
    pointer: "/gravity",
    group: "shear",
    label: "Gravity",
    kind: "boolean",
    default: true,
    tests: SHEAR_TESTS,
  },

  {
    pointer: "/stages_kPa",
    group: "oedometer",
    label: "Vertical stress stages σᵥ",
    unit: "kPa",
    kind: "numberList",
    default: STUDY_OEDOMETER_STAGES_KPA,
    tests: ["oedometer"],
  },
  {
    pointer: "/unload_reload",
    group: "oedometer",
    label: "Unload–reload loop",
    kind: "toggle",
    default: false,
    tests: ["oedometer"],
  },
  {
    pointer: "/unload_reload/from_kPa",
    group: "oedometer",
    label: "Unload from",
    unit: "kPa",
    kind: "number",
    default: 512,
    tests: ["oedometer"],
    enabledBy: "/unload_reload",
  },
  {
    pointer: "/unload_reload/to_kPa",
    group: "oedometer",
    label: "Unload to",
    unit: "kPa",
    kind: "number",
    default: 64,
    tests: ["oedometer"],
    enabledBy: "/unload_reload",
  },

  {
    pointer: "/numerics/contact_law",
    group: "numerics",
    label: "Contact law",
    kind: "choice",
    options: [
      ["hertz_mindlin", "Hertz–Mindlin"],
      ["linear_spring_dashpot", "Linear spring–dashpot"],
    ],
    default: "hertz_mindlin",
  },
  {
    pointer: "/numerics/time_step_safety",
    group: "numerics",
    label: "Time step safety factor",
    unit: "–",
    kind: "number",
    default: 0.5,
  },
  {
    pointer: "/numerics/unbalanced_force_max",
    group: "numerics",
    label: "Equilibrium: unbalanced force ≤",
    unit: "–",
    kind: "number",
    default: 0.01,
  },
  {
    pointer: "/numerics/stress_tolerance",
    group: "numerics",
    label: "Stress tolerance",
    unit: "fraction",
    kind: "number",
    default: 0.01,
  },
  {
    pointer: "/numerics/cundall_damping",
    group: "numerics",
    label: "Cundall damping λd",
    unit: "–",
    kind: "number",
    default: 0,
  },
];

/** Grading cells are named like the spec's array elements, so error pointers reach them. */
export const GRADING_DIAMETER_POINTER = "/sample/grading/diameters_mm";
export const GRADING_PASSING_POINTER = "/sample/grading/passing_percent";

/** Whether a field belongs to the spec of this test in this mode. */
export function fieldApplies(field, test, mode) {
  if (field.tests && !field.tests.includes(test)) return false;
  if (field.modes && !field.modes.includes(mode)) return false;
  return true;
}

/** A field's default for a mode, or null when it has none. */
export function defaultFor(field, mode) {
  const value = field.default;
  if (value !== null && typeof value === "object" && !Array.isArray(value)) return value[mode];
  return value;
}

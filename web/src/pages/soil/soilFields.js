// How the soil report request's fields read on the page, and the request they make: the shear
// test (biaxial or triaxial) at three or more confining stresses on `replicates` packings, the
// oedometer's stages and p_ref, the sample and the grains. What each field is (type, default,
// bounds, unit) is the contract's SoilReportRequest; its lab-spec parts are the test's LabSpec,
// as the run form's are. Pure.

import { SCHEMAS } from "../../contract/openapi.js";
import { requestFieldSchema } from "../../contract/requestSchema.js";
import { resolveFields } from "../../forms/fields.js";
import {
  buildRequest,
  startingValues,
  withFieldSetChange,
  withFieldTexts,
} from "../../forms/requestBuilder.js";

export const SOIL_ENTRIES = [
  {
    pointer: "/test",
    group: "campaign",
    label: "Shear test",
    labels: { biaxial: "Biaxial (plane strain)", triaxial: "Triaxial (3D)" },
  },
  {
    pointer: "/confining_kPa",
    group: "campaign",
    label: "Confining stresses σ3",
    hint: "three or more: m is fitted over them",
  },
  {
    pointer: "/replicates",
    group: "campaign",
    label: "Packings (replicates)",
    hint: "standard errors need two or more",
  },
  { pointer: "/p_ref_kPa", group: "campaign", label: "Reference pressure p_ref" },
  {
    pointer: "/oedometer_stages_kPa",
    group: "campaign",
    label: "Oedometer stages",
    hint: "loading stages; they must bracket p_ref",
  },
  {
    pointer: "/axial_strain_max",
    group: "campaign",
    label: "Axial strain at the end",
    unitNote: "fraction",
  },
  { pointer: "/sample/width_mm", group: "sample", label: "Width" },
  { pointer: "/sample/height_mm", group: "sample", label: "Height" },
  { pointer: "/sample/depth_mm", group: "sample", label: "Depth" },
  { pointer: "/sample/relative_density", group: "sample", label: "Relative density D_r" },
  {
    pointer: "/sample/porosity",
    group: "sample",
    label: "Porosity n",
    hint: "instead of D_r: what packs depends on the sample size and seed",
  },
  { pointer: "/sample/seed", group: "sample", label: "First packing's seed" },
  { pointer: "/material/friction_deg", group: "material", label: "Interparticle friction φ_μ" },
  { pointer: "/material/E_MPa", group: "material", label: "Particle modulus E_p" },
  { pointer: "/material/poisson", group: "material", label: "Particle Poisson's ratio ν_p" },
  { pointer: "/material/rolling_resistance", group: "material", label: "Rolling resistance μ_r" },
];

export const SOIL_GROUPS = [
  { id: "campaign", title: "Campaign: tests, stresses, packings" },
  { id: "sample", title: "Sample" },
  { id: "material", title: "Grains" },
];

const TEST_KEY = "/test";

/** The soil report form's fields for a test, as the contract declares them. */
export function soilFieldsFor(test, schemas = SCHEMAS) {
  return resolveFields(SOIL_ENTRIES, (pointer) =>
    requestFieldSchema("SoilReportRequest", pointer, { "/test": test }, schemas),
  );
}

const fieldsOf = (values, schemas) => soilFieldsFor(values.fields[TEST_KEY], schemas);

/** The biaxial report's fields at their starting values. */
export function defaultSoilValues(schemas = SCHEMAS) {
  return withFieldTexts(startingValues(soilFieldsFor("biaxial", schemas)), {
    [TEST_KEY]: "biaxial",
  });
}

/** The values after an edit: switching the test re-starts the fields the user left alone. */
export function withSoilEdit(before, key, value, schemas = SCHEMAS) {
  const changes = { [key]: value };
  if (key !== TEST_KEY) return withFieldTexts(before, changes);
  return withFieldSetChange(before, changes, (values) => fieldsOf(values, schemas));
}

/** {request, errors, runs}: runs is how many DEM runs the report asks for (per packing the
 * oedometer and one shear test per stress). */
export function buildSoilRequest(values, schemas = SCHEMAS) {
  const { request, errors } = buildRequest(fieldsOf(values, schemas), values);
  const schemaOf = (pointer) =>
    requestFieldSchema("SoilReportRequest", pointer, { "/test": values.fields[TEST_KEY] }, schemas);
  const replicates = request.replicates ?? schemaOf("/replicates")?.default ?? 1;
  const stresses = (request.confining_kPa ?? schemaOf("/confining_kPa")?.default ?? []).length;
  return { request, errors, runs: replicates * (1 + stresses) };
}

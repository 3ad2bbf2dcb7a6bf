// The lab spec as the server declares it: the OpenAPI document's LabSpec, which is made from
// the server's own table of fields and checked against it by the server's tests. Which fields a
// test has in which mode, their defaults, bounds and choices are read from here, at build time,
// so the page keeps no copy of its own to drift.

import { SCHEMAS, resolve, schemaAt } from "./openapi.js";

const variantsOf = (schemas) => schemas.LabSpec.oneOf.map((v) => resolve(v, schemas));
const testOf = (variant) => variant.properties.test.const;
const modeOfVariant = (variant) => variant.properties.mode.const;

/** The tests the server runs, in the document's order. */
export const LAB_TESTS = [...new Set(variantsOf(SCHEMAS).map(testOf))];

/** The modes a test runs in, its default first (the one a spec may leave out). */
export function modesOf(test, schemas = SCHEMAS) {
  const variants = variantsOf(schemas).filter((variant) => testOf(variant) === test);
  const byDefault = (variant) => (variant.required?.includes("mode") ? 1 : 0);
  return variants.sort((a, b) => byDefault(a) - byDefault(b)).map(modeOfVariant);
}

/** A field's JSON Schema in a test and mode, or null where that test has no such field. */
export function fieldSchema(pointer, test, mode, schemas = SCHEMAS) {
  const variant = variantsOf(schemas).find((v) => testOf(v) === test && modeOfVariant(v) === mode);
  return variant ? schemaAt(variant, pointer, {}, schemas) : null;
}

/** The leaf fields of a test in a mode, as JSON pointers (objects are walked, not listed). */
export function leafPointers(test, mode) {
  const pointers = [];
  const walk = (schema, prefix) => {
    for (const [key, property] of Object.entries(schema.properties ?? {})) {
      const resolved = resolve(property);
      if (resolved.properties) walk(resolved, `${prefix}/${key}`);
      else pointers.push(`${prefix}/${key}`);
    }
  };
  walk(fieldSchema("", test, mode), "");
  return pointers;
}

const studyDefault = (pointer, test) => fieldSchema(pointer, test, modesOf(test)[0]).default;

/** Grading cells are named like the spec's array elements, so error pointers reach them. */
export const GRADING_DIAMETER_POINTER = "/sample/grading/diameters_mm";
export const GRADING_PASSING_POINTER = "/sample/grading/passing_percent";
export const GRADING_KIND_POINTER = "/sample/grading/kind";

/** The study's grading (its Table 3.2), as the server's default: [diameter mm, % passing]. */
export const STUDY_GRADING = Object.freeze(
  studyDefault(GRADING_DIAMETER_POINTER, "biaxial").map((d, k) =>
    Object.freeze([d, studyDefault(GRADING_PASSING_POINTER, "biaxial")[k]]),
  ),
);

/** The study's oedometer stages, as the server's default: 1 kPa doubling up to 32768 kPa. */
export const STUDY_OEDOMETER_STAGES_KPA = Object.freeze(studyDefault("/stages_kPa", "oedometer"));

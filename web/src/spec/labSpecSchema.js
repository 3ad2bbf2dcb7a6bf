// The lab spec as the server declares it: the OpenAPI document's LabSpec (service/server/
// openapi.json), which is made from the server's own table of fields and checked against it by
// the server's tests. Which fields a test has in which mode, their defaults, bounds and choices
// are read from here, at build time, so the page keeps no copy of its own to drift.

import { components } from "../../../contract/openapi.json";

const schemas = components.schemas;

const resolve = (schema) =>
  schema && schema.$ref ? resolve(schemas[schema.$ref.split("/").at(-1)]) : schema;

const VARIANTS = schemas.LabSpec.oneOf.map(resolve);

const testOf = (variant) => variant.properties.test.const;
const modeOfVariant = (variant) => variant.properties.mode.const;

/** The tests the server runs, in the document's order. */
export const LAB_TESTS = [...new Set(VARIANTS.map(testOf))];

/** The modes a test runs in, its default first (the one a spec may leave out). */
export function modesOf(test) {
  const variants = VARIANTS.filter((variant) => testOf(variant) === test);
  const byDefault = (variant) => (variant.required?.includes("mode") ? 1 : 0);
  return variants.sort((a, b) => byDefault(a) - byDefault(b)).map(modeOfVariant);
}

/** A field's JSON Schema in a test and mode, or null where that test has no such field. */
export function fieldSchema(pointer, test, mode) {
  let schema = VARIANTS.find((v) => testOf(v) === test && modeOfVariant(v) === mode) ?? null;
  for (const key of pointer.split("/").slice(1)) {
    schema = resolve(schema?.properties?.[key]) ?? null;
  }
  return schema;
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

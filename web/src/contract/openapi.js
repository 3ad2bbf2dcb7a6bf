// The contract the page is built against: the OpenAPI document the server serves
// (contract/openapi.json), compiled into the page at build time. This folder owns reading it:
// following $ref, walking properties to a field, choosing the variant of a oneOf that the
// request's own constants select, and a field's facts (type, default, bounds, choices, unit).
// It imports nothing of the page; everything that needs a field's facts comes here, so no other
// module keeps a default, a range or a unit of its own.

import document from "../../../contract/openapi.json";

export const SCHEMAS = document.components.schemas;

export function resolve(schema, schemas = SCHEMAS) {
  let seen = schema;
  while (seen?.$ref) seen = schemas[seen.$ref.split("/").at(-1)];
  return seen ?? null;
}

// A oneOf is told apart by its constants (a lab spec's test and mode, a sweep design's kind):
// the variant whose constants all agree with what the request holds, or, where the request
// leaves a constant out, the one whose constant is also its default.
function variantFor(variants, prefix, selection, schemas) {
  const resolved = variants.map((variant) => resolve(variant, schemas));
  const agrees = (variant, lenient) =>
    Object.entries(variant.properties ?? {}).every(([key, property]) => {
      const constant = resolve(property, schemas)?.const;
      if (constant === undefined) return true;
      const chosen = selection[`${prefix}/${key}`];
      if (chosen === undefined) return lenient || resolve(property, schemas).default === constant;
      return chosen === constant;
    });
  return resolved.find((v) => agrees(v, false)) ?? resolved.find((v) => agrees(v, true)) ?? null;
}

function discriminator(variants, key, schemas) {
  const constants = variants.map((v) => resolve(resolve(v, schemas).properties?.[key], schemas));
  const values = constants.map((property) => property?.const).filter((c) => c !== undefined);
  const byDefault = constants.find((property) => property?.default === property?.const);
  return { type: "string", enum: values, default: byDefault?.const ?? values[0] };
}

/**
 * The schema of the field at a JSON pointer, or null where the schema declares no such field.
 * selection: {pointer: value} of the constants that pick a oneOf's variant.
 * An object declared without properties answers itself (the caller decides where else to look).
 */
export function schemaAt(root, pointer, selection = {}, schemas = SCHEMAS) {
  let schema = resolve(root, schemas);
  let prefix = "";
  for (const key of pointer.split("/").slice(1)) {
    const variants = schema?.oneOf;
    if (variants) schema = variantFor(variants, prefix, selection, schemas);
    if (schema && !schema.properties && schema.type === "object") return schema;
    schema = resolve(schema?.properties?.[key], schemas);
    // The constant that tells the variants apart is a choice among them all.
    if (variants && schema?.const !== undefined) return discriminator(variants, key, schemas);
    prefix = `${prefix}/${key}`;
  }
  if (schema?.oneOf) schema = variantFor(schema.oneOf, prefix, selection, schemas);
  return schema ?? null;
}

const typesOf = (schema) => (Array.isArray(schema.type) ? schema.type : [schema.type]);

/** The facts of a field that the form reads: how it is typed, where it starts, its bounds. */
export function fieldFacts(schema) {
  const types = typesOf(schema);
  const items = schema.items ? fieldFacts(schema.items) : null;
  return {
    types,
    nullable: types.includes("null"),
    list: types.includes("array"),
    integer: types.includes("integer") || items?.integer === true,
    boolean: types.includes("boolean"),
    pair: schema.minItems === 2 && schema.maxItems === 2,
    default: schema.default,
    example: schema.examples?.[0],
    enum: schema.enum ?? null,
    unit: schema["x-unit"] ?? null,
    description: schema.description ?? null,
    minimum: schema.minimum,
    maximum: schema.maximum,
    exclusiveMinimum: schema.exclusiveMinimum,
    exclusiveMaximum: schema.exclusiveMaximum,
  };
}

// How a declared unit is written for people.
const UNIT_TEXT = { deg: "°", kg_m3: "kg/m³", "kg/m3": "kg/m³" };

export const unitText = (unit) => (unit ? (UNIT_TEXT[unit] ?? unit) : null);

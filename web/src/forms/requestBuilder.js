// The one way form values become a request and a request becomes form values again, for the
// run form, the calibration form and the sweep form alike. A form's fields are its page's
// presentation entries joined with what the contract declares of each (fields.js); values are
// what the inputs hold, as typed: {fields: {key: text | boolean}, grading?: [[d_mm, %]] as text}.
// Numbers are parsed here, not range-checked: the server owns the ranges and names the field it
// refuses, and the form shows that message where the field is.

import {
  GRADING_DIAMETER_POINTER,
  GRADING_KIND_POINTER,
  GRADING_PASSING_POINTER,
} from "../contract/labSpec.js";
import { setAt, valueAt } from "./jsonPointer.js";
import { formatNumberList, parseNumber, parseNumberList } from "./numberParsing.js";

// Stored requests from before the server kept numbers as written carry binary noise
// (0.8999999999999999 mm); twelve significant digits are more than any input here means.
const tidy = (value) => (typeof value === "number" ? Number(value.toPrecision(12)) : value);

/** How a value reads in its field's input. */
export function formText(field, value) {
  if (field.kind === "boolean" || field.kind === "toggle") return Boolean(value);
  if (value === null || value === undefined) return "";
  if (Array.isArray(value)) return formatNumberList(value.map(tidy));
  return String(tidy(value));
}

function readNumber(field, text, errors) {
  const value = parseNumber(text);
  // A blank entry: null where the contract takes null (the server derives the value), else
  // left out (the server's default applies, or it names the field it needs).
  if (value === null) return field.nullable ? { value: null } : {};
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

function readList(field, text, errors) {
  const parsed = parseNumberList(text);
  if (parsed.error) {
    errors.push({ pointer: `${field.pointer}/${parsed.index}`, message: parsed.error });
    return {};
  }
  if (field.kind === "pair") {
    // One value fixes the parameter: lower = upper.
    if (parsed.values.length === 1) return { value: [parsed.values[0], parsed.values[0]] };
    if (parsed.values.length === 2) return { value: parsed.values };
    errors.push({
      pointer: field.pointer,
      message: "needs two values: lower, upper (or one to fix it)",
    });
    return {};
  }
  if (parsed.values.length === 0) {
    // A list the contract gives no default of is the server's to fill.
    if (field.optional) return field.nullable ? { value: null } : {};
    errors.push({ pointer: field.pointer, message: "needs at least one value" });
    return {};
  }
  return { value: parsed.values };
}

function readField(field, text, errors) {
  if (field.kind === "choice") return { value: text };
  if (field.kind === "boolean") return { value: Boolean(text) };
  if (field.kind === "toggle") return { value: text ? {} : null };
  if (field.kind === "numberList" || field.kind === "pair") return readList(field, text, errors);
  return readNumber(field, text, errors);
}

function readGrading(rows, request, errors) {
  if (rows.length === 0) {
    errors.push({ pointer: GRADING_DIAMETER_POINTER, message: "needs at least one size" });
    return;
  }
  const diameters = [];
  const passing = [];
  rows.forEach(([diameterText, passingText], index) => {
    for (const [text, pointer, into] of [
      [diameterText, GRADING_DIAMETER_POINTER, diameters],
      [passingText, GRADING_PASSING_POINTER, passing],
    ]) {
      const value = parseNumber(text);
      if (Number.isFinite(value)) into.push(value);
      else
        errors.push({
          pointer: `${pointer}/${index}`,
          message: value === null ? "is empty" : "is not a number",
        });
    }
  });
  setAt(request, GRADING_DIAMETER_POINTER, diameters);
  setAt(request, GRADING_PASSING_POINTER, passing);
}

/** The form values of fields at their starting values. */
export function startingValues(fields, grading) {
  const values = { fields: {} };
  for (const field of fields) values.fields[field.key] = formText(field, field.start);
  if (grading) values.grading = grading.map((row) => row.map(String));
  return values;
}

/** New form values: these with the texts of some fields changed. */
export function withFieldTexts(values, changes) {
  return { ...values, fields: { ...values.fields, ...changes } };
}

/**
 * Moves the values to another set of fields (another test, another design): a field the user
 * left at its starting value takes the new one, so a triaxial starts from its own sample.
 */
export function followStartingValues(values, oldFields, newFields) {
  const fields = { ...values.fields };
  const before = new Map(oldFields.map((field) => [field.key, formText(field, field.start)]));
  for (const field of newFields)
    if (!(field.key in fields) || fields[field.key] === before.get(field.key))
      fields[field.key] = formText(field, field.start);
  return { ...values, fields };
}

/**
 * The values after an edit that changes which fields the form has (the test, the design's
 * kind), moved to those fields by followStartingValues; fieldsOf(values) gives a form's fields.
 */
export function withFieldSetChange(values, changes, fieldsOf) {
  const after = withFieldTexts(values, changes);
  return followStartingValues(after, fieldsOf(values), fieldsOf(after));
}

/**
 * Returns {request, errors: [{pointer, message}]}; the request leaves out what could not be
 * read. fields: those that apply now; a field whose toggle is off is not sent.
 */
export function buildRequest(fields, values) {
  const request = {};
  const errors = [];
  // The grading's table is read where its kind is, so the messages come in the form's order.
  const gradingAt = fields.findIndex((field) => field.pointer === GRADING_KIND_POINTER);
  fields.forEach((field, index) => {
    if (index === gradingAt && values.grading) readGrading(values.grading, request, errors);
    if (field.enabledBy && !values.fields[field.enabledBy]) return;
    const read = readField(field, values.fields[field.key], errors);
    if ("value" in read) setAt(request, field.pointer, read.value);
  });
  if (gradingAt < 0 && values.grading) readGrading(values.grading, request, errors);
  return { request, errors };
}

/** The form values that would send this request again (a stored one, to edit and resubmit). */
export function valuesFromRequest(fields, request, start) {
  const values = { ...start, fields: { ...start.fields } };
  for (const field of fields) {
    const value = valueAt(request, field.pointer);
    if (value !== undefined || field.kind === "toggle")
      values.fields[field.key] = formText(field, value);
    // Left out: blank where the contract's default is null (or there is none), else the start.
    else if (field.optional && (field.facts.default ?? null) === null)
      values.fields[field.key] = "";
  }
  // The contract's rule for density: a porosity given without a relative density asks for none.
  const sample = request?.sample;
  if (
    sample &&
    typeof sample.porosity === "number" &&
    sample.relative_density === undefined &&
    "/sample/relative_density" in values.fields
  )
    values.fields["/sample/relative_density"] = "";
  const diameters = valueAt(request, GRADING_DIAMETER_POINTER);
  const passing = valueAt(request, GRADING_PASSING_POINTER);
  if (values.grading && Array.isArray(diameters) && Array.isArray(passing))
    values.grading = diameters.map((d, k) => [String(tidy(d)), String(tidy(passing[k] ?? ""))]);
  return values;
}

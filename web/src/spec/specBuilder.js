// Form values → the lab spec the server is sent, and back. Form values are what the inputs
// hold, as typed: {fields: {pointer: text | boolean}, grading: [[diameter_mm, passing_percent]]}
// as text. Numbers are parsed here, not range-checked: the server owns the ranges and names the
// field it refuses, and the form shows that message where the field is.

import { setAt, valueAt } from "./jsonPointer.js";
import { formatNumberList, parseNumber, parseNumberList } from "./numberParsing.js";
import {
  GRADING_DIAMETER_POINTER,
  GRADING_PASSING_POINTER,
  SPEC_FIELDS,
  STUDY_GRADING,
  defaultFor,
  fieldApplies,
  modeOf,
} from "./specFields.js";

// Specs stored before the server kept numbers as written carry binary noise
// (0.8999999999999999 mm); twelve significant digits are more than any input of this form means.
const tidy = (value) => (typeof value === "number" ? Number(value.toPrecision(12)) : value);

function formText(field, value) {
  if (field.kind === "boolean" || field.kind === "toggle") return Boolean(value);
  if (value === null || value === undefined) return "";
  if (Array.isArray(value)) return formatNumberList(value.map(tidy));
  return String(tidy(value));
}

/** The study's defaults for a test, as the form shows them. */
export function defaultFormValues(test = "biaxial") {
  const mode = modeOf(test);
  const fields = {};
  for (const field of SPEC_FIELDS)
    fields[field.pointer] = formText(field, defaultFor(field, test, mode));
  fields["/test"] = test;
  return { fields, grading: STUDY_GRADING.map((row) => row.map(String)) };
}

/**
 * Switches the test kind. Fields whose default depends on the mode (sample size, porosity)
 * follow the new mode unless the user changed them, so a triaxial starts from its own sample.
 */
export function withTest(values, test) {
  const oldTest = values.fields["/test"];
  const oldMode = modeOf(oldTest, values.fields["/mode"]);
  const newMode = modeOf(test, values.fields["/mode"]);
  const fields = { ...values.fields, "/test": test };
  for (const field of SPEC_FIELDS) {
    if (field.pointer === "/test") continue;
    const was = formText(field, defaultFor(field, oldTest, oldMode));
    if (fields[field.pointer] === was)
      fields[field.pointer] = formText(field, defaultFor(field, test, newMode));
  }
  return { ...values, fields };
}

function readNumber(field, text, errors) {
  const value = parseNumber(text);
  if (value === null) return field.optional ? { value: null } : {};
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

function readNumberList(field, text, errors) {
  const parsed = parseNumberList(text);
  if (parsed.error) {
    errors.push({ pointer: `${field.pointer}/${parsed.index}`, message: parsed.error });
    return {};
  }
  if (parsed.values.length === 0) {
    errors.push({ pointer: field.pointer, message: "needs at least one value" });
    return {};
  }
  return { value: parsed.values };
}

function readGrading(rows, spec, errors) {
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
  setAt(spec, GRADING_DIAMETER_POINTER, diameters);
  setAt(spec, GRADING_PASSING_POINTER, passing);
}

/** Returns {spec, errors: [{pointer, message}]}; the spec leaves out what could not be read. */
export function buildSpec(values) {
  const { fields } = values;
  const test = fields["/test"];
  const mode = modeOf(test, fields["/mode"]);
  const spec = { test, mode };
  const errors = [];
  for (const field of SPEC_FIELDS) {
    if (field.pointer === "/test" || field.pointer === "/mode") continue;
    if (!fieldApplies(field, test, mode)) continue;
    if (field.enabledBy && !fields[field.enabledBy]) continue;
    const text = fields[field.pointer];
    let read = {};
    if (field.kind === "choice") read = { value: text };
    else if (field.kind === "boolean") read = { value: Boolean(text) };
    else if (field.kind === "toggle") read = { value: text ? {} : null };
    else if (field.kind === "numberList") read = readNumberList(field, text, errors);
    else read = readNumber(field, text, errors);
    if (field.pointer === "/sample/grading/kind") readGrading(values.grading, spec, errors);
    if ("value" in read) setAt(spec, field.pointer, read.value);
  }
  return { spec, errors };
}

/** The form values that would send this spec again (a run's spec, to edit and resubmit). */
export function formValuesFromSpec(spec) {
  const test = spec.test ?? "biaxial";
  const values = defaultFormValues(test);
  const mode = modeOf(test, spec.mode);
  values.fields["/mode"] = mode;
  for (const field of SPEC_FIELDS) {
    if (field.pointer === "/test" || field.pointer === "/mode") continue;
    const value = valueAt(spec, field.pointer);
    if (field.kind === "toggle") values.fields[field.pointer] = Boolean(value);
    else if (value !== undefined) values.fields[field.pointer] = formText(field, value);
    else values.fields[field.pointer] = formText(field, defaultFor(field, test, mode));
  }
  const diameters = valueAt(spec, GRADING_DIAMETER_POINTER);
  const passing = valueAt(spec, GRADING_PASSING_POINTER);
  if (Array.isArray(diameters) && Array.isArray(passing)) {
    values.grading = diameters.map((d, k) => [String(tidy(d)), String(tidy(passing[k] ?? ""))]);
  }
  return values;
}

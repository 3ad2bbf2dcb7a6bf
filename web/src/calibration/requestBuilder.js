// Form values → the calibration request the server is sent, and back. Form values are what the
// inputs hold, as typed: {fields: {pointer: text}, grading: [[diameter_mm, passing_percent]]}.
// Numbers are parsed here, not range-checked: the server owns the ranges and names the field it
// refuses, and the form shows that message where the field is.

import { setAt, valueAt } from "../spec/jsonPointer.js";
import { parseNumber, parseNumberList } from "../spec/numberParsing.js";
import {
  GRADING_DIAMETER_POINTER,
  GRADING_PASSING_POINTER,
  STUDY_GRADING,
} from "../spec/specFields.js";
import { CALIBRATION_FIELDS, defaultOf, fieldApplies, modeOfTest } from "./calibrationFields.js";

const tidy = (value) => (typeof value === "number" ? Number(value.toPrecision(12)) : value);

function formText(value) {
  if (value === null || value === undefined) return "";
  if (Array.isArray(value)) return value.map((v) => String(tidy(v))).join(", ");
  return String(tidy(value));
}

export function defaultCalibrationValues(test = "biaxial") {
  const mode = modeOfTest(test);
  const fields = {};
  for (const field of CALIBRATION_FIELDS) fields[field.pointer] = formText(defaultOf(field, mode));
  fields["/test"] = test;
  return { fields, grading: STUDY_GRADING.map((row) => row.map(String)) };
}

/** Switches the test; fields whose default depends on the mode follow unless they were edited. */
export function withCalibrationTest(values, test) {
  const oldMode = modeOfTest(values.fields["/test"]);
  const newMode = modeOfTest(test);
  const fields = { ...values.fields, "/test": test };
  for (const field of CALIBRATION_FIELDS) {
    if (fields[field.pointer] === formText(defaultOf(field, oldMode)))
      fields[field.pointer] = formText(defaultOf(field, newMode));
  }
  return { ...values, fields };
}

function readField(field, text, errors) {
  if (field.kind === "choice") return { value: text };
  if (field.kind === "pair") {
    const parsed = parseNumberList(text);
    if (parsed.error) {
      errors.push({ pointer: `${field.pointer}/${parsed.index}`, message: parsed.error });
      return {};
    }
    if (parsed.values.length === 1) return { value: [parsed.values[0], parsed.values[0]] };
    if (parsed.values.length !== 2) {
      errors.push({
        pointer: field.pointer,
        message: "needs two values: lower, upper (or one to fix it)",
      });
      return {};
    }
    return { value: parsed.values };
  }
  const value = parseNumber(text);
  if (value === null) {
    if (field.optional) return {};
    errors.push({ pointer: field.pointer, message: "is required" });
    return {};
  }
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

/** Returns {request, errors: [{pointer, message}]}; the request leaves out what could not be read. */
export function buildCalibrationRequest(values) {
  const mode = modeOfTest(values.fields["/test"]);
  const request = {};
  const errors = [];
  for (const field of CALIBRATION_FIELDS) {
    if (!fieldApplies(field, mode)) continue;
    const read = readField(field, values.fields[field.pointer], errors);
    if ("value" in read) setAt(request, field.pointer, read.value);
  }
  readGrading(values.grading, request, errors);
  const targets = request.targets ?? {};
  if (!["friction_deg", "residual_friction_deg", "E_MPa", "poisson"].some((k) => k in targets))
    errors.push({ pointer: "/targets", message: "give at least one target" });
  return { request, errors };
}

/** The form values that would send this request again (a stored calibration, to edit). */
export function calibrationValuesFromRequest(request) {
  const test = request?.test === "triaxial" ? "triaxial" : "biaxial";
  const values = defaultCalibrationValues(test);
  for (const field of CALIBRATION_FIELDS) {
    const value = valueAt(request, field.pointer);
    if (value !== undefined) values.fields[field.pointer] = formText(value);
    else if (field.optional) values.fields[field.pointer] = "";
  }
  const diameters = valueAt(request, GRADING_DIAMETER_POINTER);
  const passing = valueAt(request, GRADING_PASSING_POINTER);
  if (Array.isArray(diameters) && Array.isArray(passing))
    values.grading = diameters.map((d, k) => [String(tidy(d)), String(tidy(passing[k] ?? ""))]);
  return values;
}

/** True when a peak friction target asks for more than smooth spheres give but μ_r is fixed at 0. */
export function needsRollingResistance(values, limitDeg) {
  const friction = parseNumber(values.fields["/targets/friction_deg"]);
  const rolling = parseNumberList(values.fields["/bounds/rolling_resistance"]);
  const upper = rolling.values?.length ? Math.max(...rolling.values) : 0;
  return Number.isFinite(friction) && friction > limitDeg && !(upper > 0);
}

// The calibration form's values ↔ the calibration request, through the one request builder,
// and the two things only a calibration asks of its values: at least one target, and a word
// when the peak friction asked for needs rolling resistance that the bounds keep at 0.

import { STUDY_GRADING } from "../../contract/labSpec.js";
import { SCHEMAS } from "../../contract/openapi.js";
import { parseNumber, parseNumberList } from "../../forms/numberParsing.js";
import {
  buildRequest,
  startingValues,
  valuesFromRequest,
  withFieldSetChange,
} from "../../forms/requestBuilder.js";
import { TARGETS, calibrationFieldsFor } from "./calibrationFields.js";

export function defaultCalibrationValues(test = "biaxial", schemas = SCHEMAS) {
  const values = startingValues(calibrationFieldsFor(test, schemas), STUDY_GRADING);
  values.fields["/test"] = test;
  return values;
}

/** Switches the test; fields whose default depends on the mode follow unless they were edited. */
export function withCalibrationTest(values, test, schemas = SCHEMAS) {
  const fieldsOf = (v) => calibrationFieldsFor(v.fields["/test"], schemas);
  return withFieldSetChange(values, { "/test": test }, fieldsOf);
}

/** Returns {request, errors: [{pointer, message}]}; the request leaves out what could not be read. */
export function buildCalibrationRequest(values, schemas = SCHEMAS) {
  const fields = calibrationFieldsFor(values.fields["/test"], schemas);
  const { request, errors } = buildRequest(fields, values);
  // A target is one with a value: null is the contract's "not a target".
  if (!TARGETS.some((name) => (request.targets ?? {})[name] != null))
    errors.push({ pointer: "/targets", message: "give at least one target" });
  return { request, errors };
}

/** The form values that would send this request again (a stored calibration, to edit). */
export function calibrationValuesFromRequest(request, schemas = SCHEMAS) {
  const test = request?.test === "triaxial" ? "triaxial" : "biaxial";
  const start = defaultCalibrationValues(test, schemas);
  return valuesFromRequest(calibrationFieldsFor(test, schemas), request, start);
}

/** True when a peak friction target asks for more than smooth spheres give but μ_r is fixed at 0. */
export function needsRollingResistance(values, limitDeg) {
  const friction = parseNumber(values.fields["/targets/friction_deg"]);
  const rolling = parseNumberList(values.fields["/bounds/rolling_resistance"]);
  const upper = rolling.values?.length ? Math.max(...rolling.values) : 0;
  return Number.isFinite(friction) && friction > limitDeg && !(upper > 0);
}

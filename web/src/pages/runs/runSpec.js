// The run form's values ↔ the lab spec it sends, through the one request builder: the test and
// the mode pick the LabSpec variant whose fields the form has.

import { GRADING_KIND_POINTER, STUDY_GRADING } from "../../contract/labSpec.js";
import {
  buildRequest,
  startingValues,
  valuesFromRequest,
  withFieldSetChange,
} from "../../forms/requestBuilder.js";
import { modeOf, runFieldsFor } from "./runFields.js";

const fieldsOf = (values) => {
  const test = values.fields["/test"];
  return runFieldsFor(test, modeOf(test, values.fields["/mode"]));
};

/** The study's defaults for a test, as the form shows them. */
export function defaultFormValues(test = "biaxial") {
  const values = startingValues(runFieldsFor(test, modeOf(test)), STUDY_GRADING);
  values.fields["/test"] = test;
  return values;
}

/**
 * Switches the test kind. Fields whose default depends on the mode (sample size, porosity)
 * follow the new mode unless the user changed them, so a triaxial starts from its own sample.
 */
export function withTest(values, test) {
  return withFieldSetChange(values, { "/test": test }, fieldsOf);
}

/** Returns {spec, errors: [{pointer, message}]}; the spec leaves out what could not be read. */
export function buildSpec(values) {
  const test = values.fields["/test"];
  const mode = modeOf(test, values.fields["/mode"]);
  const fields = fieldsOf(values).filter((f) => f.pointer !== "/test" && f.pointer !== "/mode");
  const hasGrading = fields.some((field) => field.pointer === "/sample/grading/kind");
  const { request, errors } = buildRequest(
    fields,
    hasGrading ? values : { ...values, grading: null },
  );
  return { spec: { test, mode, ...request }, errors };
}

/** The form values that would send this spec again (a run's spec, to edit and resubmit). */
export function formValuesFromSpec(spec) {
  const test = spec.test ?? "biaxial";
  const mode = modeOf(test, spec.mode);
  const fields = runFieldsFor(test, mode);
  const start = startingValues(fields, STUDY_GRADING);
  Object.assign(start.fields, { "/test": test, "/mode": mode });
  const read = fields.filter((field) => field.pointer !== "/test" && field.pointer !== "/mode");
  return valuesFromRequest(read, spec, start);
}

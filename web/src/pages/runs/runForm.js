// The form that composes a run: test, grains, walls, sample and grading, the test's own fields
// and the numerics, pre-filled with the study's defaults (the contract's LabSpec).

import { submitRun } from "../../api/client.js";
import { createRequestForm } from "../../forms/requestForm.js";
import { RUN_GROUPS, modeOf, runFieldsFor } from "./runFields.js";
import { buildSpec, defaultFormValues, withTest } from "./runSpec.js";

/**
 * @param {{onSubmitted: (id: number, {cached: boolean}) => void}} callbacks
 * @returns {{element: HTMLElement, load: (values) => void}}
 */
export function createRunForm({ onSubmitted }) {
  return createRequestForm({
    className: "run-form",
    submitText: "Run",
    groups: RUN_GROUPS,
    fieldsFor: (values) => {
      const test = values.fields["/test"];
      return runFieldsFor(test, modeOf(test, values.fields["/mode"]));
    },
    reset: (values) => defaultFormValues(values?.fields["/test"] ?? "biaxial"),
    change: (edited, key, value, before) => (key === "/test" ? withTest(before, value) : edited),
    // The test and the mode change which fields exist; a toggle enables its fields.
    structural: (field) =>
      field.pointer === "/test" || field.pointer === "/mode" || field.kind === "toggle",
    build: (values) => {
      const { spec, errors } = buildSpec(values);
      return { request: spec, errors };
    },
    send: submitRun,
    onSubmitted,
    preview: { testid: "spec-json", summary: "JSON spec to send" },
    resetButton: {
      text: "Study defaults",
      title: "Reset every field to the study's value for this test",
    },
  });
}

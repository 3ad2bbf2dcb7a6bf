// The form that composes a run: test, grains, walls, sample and grading, the test's own fields
// and the numerics, pre-filled with the study's defaults. It shows the JSON it will send and
// puts each refusal (its own parsing, or the server's 400) next to the field it is about.

import { ApiError, submitRun } from "../api/client.js";
import { buildSpec, defaultFormValues, withTest } from "../spec/specBuilder.js";
import { SPEC_FIELDS, choicesOf, fieldApplies, modeOf } from "../spec/specFields.js";
import { h } from "../ui/dom.js";
import { clearFieldError, clearFieldErrors, showFieldErrors } from "./fieldErrors.js";
import { fieldInput } from "./fieldInput.js";
import { gradingTable } from "./gradingTable.js";

const GROUPS = [
  { id: "test", title: "Test" },
  { id: "material", title: "Grains" },
  { id: "walls", title: "Walls" },
  { id: "sample", title: "Sample" },
  { id: "grading", title: "Grading" },
  { id: "shear", title: "Shearing" },
  { id: "oedometer", title: "Loading stages" },
  { id: "numerics", title: "Numerics", collapsed: true },
];

/**
 * @param {{onSubmitted: (id: number, {cached: boolean}) => void}} callbacks
 * @returns {{element: HTMLElement, load: (values) => void}}
 */
export function createRunForm({ onSubmitted }) {
  let values = defaultFormValues("biaxial");
  const banner = h("div", { class: "form-banner", role: "alert", hidden: true });
  const groupsHolder = h("div", { class: "form-groups" });
  const preview = h("pre", { class: "spec-json", dataset: { testid: "spec-json" } });
  const submitButton = h("button", { type: "submit", class: "primary", text: "Run" });
  const form = h(
    "form",
    { class: "run-form", novalidate: true, onSubmit: (event) => submit(event) },
    banner,
    groupsHolder,
    h("details", { class: "spec-preview" }, h("summary", { text: "JSON spec to send" }), preview),
    h(
      "div",
      { class: "form-actions" },
      submitButton,
      h("button", {
        type: "button",
        text: "Study defaults",
        title: "Reset every field to the study's value for this test",
        onClick: () => load(defaultFormValues(values.fields["/test"])),
      }),
    ),
  );

  function updatePreview() {
    preview.textContent = JSON.stringify(buildSpec(values).spec, null, 2);
  }

  function setField(pointer, value) {
    values = { ...values, fields: { ...values.fields, [pointer]: value } };
    clearFieldError(form, pointer);
    if (pointer === "/test") values = withTest(values, value);
    // The test and the mode change which fields exist; a toggle enables its fields.
    const field = SPEC_FIELDS.find((one) => one.pointer === pointer);
    if (pointer === "/test" || pointer === "/mode" || field?.kind === "toggle") render();
    updatePreview();
  }

  function renderGroup(group, test, mode) {
    const fields = SPEC_FIELDS.filter(
      (field) => field.group === group.id && fieldApplies(field, test, mode),
    );
    const extra = group.id === "grading" ? gradingTable(() => values.grading, setGrading) : null;
    if (fields.length === 0 && !extra) return null;
    const inputs = fields.map((field) =>
      fieldInput(field, values.fields[field.pointer], (value) => setField(field.pointer, value), {
        disabled: field.enabledBy ? !values.fields[field.enabledBy] : false,
        choices: field.kind === "choice" ? choicesOf(field, test, mode) : [],
      }),
    );
    const body = h("div", { class: "field-grid" }, inputs);
    if (group.collapsed) {
      return h(
        "details",
        { class: "group", dataset: { group: group.id } },
        h("summary", { text: group.title }),
        body,
      );
    }
    return h(
      "fieldset",
      { class: "group", dataset: { group: group.id } },
      h("legend", { text: group.title }),
      body,
      extra,
    );
  }

  function setGrading(rows, { structural }) {
    values = { ...values, grading: rows };
    if (structural) render();
    updatePreview();
  }

  function render() {
    const test = values.fields["/test"];
    const mode = modeOf(test, values.fields["/mode"]);
    const openGroups = new Set(
      [...form.querySelectorAll("details.group[open]")].map((d) => d.dataset.group),
    );
    groupsHolder.replaceChildren(
      ...GROUPS.map((group) => renderGroup(group, test, mode)).filter(Boolean),
    );
    for (const details of groupsHolder.querySelectorAll("details.group"))
      details.open = openGroups.has(details.dataset.group);
  }

  function load(newValues) {
    values = newValues;
    clearFieldErrors(form, banner);
    render();
    updatePreview();
  }

  async function submit(event) {
    event.preventDefault();
    const { spec, errors } = buildSpec(values);
    if (errors.length > 0) {
      showFieldErrors(form, banner, errors);
      return;
    }
    clearFieldErrors(form, banner);
    submitButton.disabled = true;
    submitButton.textContent = "Submitting…";
    try {
      const { status, body } = await submitRun(spec);
      onSubmitted(body.id, { cached: status === 200 });
    } catch (error) {
      const refused = error instanceof ApiError && error.status === 400;
      const pointer = refused && error.field ? error.field : "/";
      showFieldErrors(form, banner, [{ pointer, message: error.message }]);
    } finally {
      submitButton.disabled = false;
      submitButton.textContent = "Run";
    }
  }

  load(values);
  return { element: form, load };
}

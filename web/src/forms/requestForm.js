// forms/ owns the one form mechanism (this module), the one request builder (requestBuilder.js)
// and joining a page's presentation entries to the contract's fields (fields.js), with the
// inputs, the grading table, number parsing and where a refusal's message goes. It may import
// api/, contract/, ui/; never a page: a page gives it its fields.
//
// The one form mechanism: the run, calibration and sweep forms are this, given their fields.
// It draws the groups of fields (a collapsed group is a <details>), the grading table where a
// group asks for it, shows the JSON it will send, and puts each refusal (its own parsing, or the
// server's 400) next to the field it is about. The form keeps its values for the whole visit.

import { ApiError } from "../api/client.js";
import { h, replaceContent } from "../ui/dom.js";
import { clearFieldError, clearFieldErrors, showFieldErrors } from "./fieldErrors.js";
import { errorSlot, fieldInput } from "./fieldInput.js";
import { gradingTable } from "./gradingTable.js";
import { withFieldTexts } from "./requestBuilder.js";

/**
 * @param {object} spec
 * @param {string} spec.className the form's class (the e2e test finds forms by it)
 * @param {{id: string, title: string, collapsed?: boolean, grading?: boolean}[]} spec.groups
 * @param {(values) => object[]} spec.fieldsFor the fields that apply to these values
 * @param {(values) => object} spec.reset the values the reset button loads
 * @param {(edited, key: string, value, before) => object} [spec.change] the values after an
 *   edit (switching the test re-starts the fields the user left alone)
 * @param {(field) => boolean} spec.structural whether editing the field changes which fields exist
 * @param {(values) => {request: object, errors: object[]}} spec.build
 * @param {(request) => Promise<{status: number, body: object}>} spec.send
 * @param {{element: HTMLElement, update: (values) => void, group?: string}[]} [spec.notes]
 *   lines that follow the values (in a group, or under the groups)
 * @param {{testid: string, summary: string}} [spec.preview] the JSON to send, folded
 * @param {{text: string, title: string}} [spec.resetButton]
 * @param {boolean} [spec.groupErrorSlots] a slot per group for messages about the whole group
 * @returns {{element: HTMLElement, load: (values) => void}}
 */
export function createRequestForm(spec) {
  const notes = spec.notes ?? [];
  let values = spec.reset(null);
  const banner = h("div", { class: "form-banner", role: "alert", hidden: true });
  const groupsHolder = h("div", { class: "form-groups" });
  const preview = spec.preview
    ? h("pre", { class: "spec-json", dataset: { testid: spec.preview.testid } })
    : null;
  const submitButton = h("button", { type: "submit", class: "primary", text: spec.submitText });
  const form = h(
    "form",
    {
      class: spec.className,
      novalidate: true,
      "aria-label": spec.ariaLabel,
      onSubmit: (event) => submit(event),
    },
    banner,
    groupsHolder,
    notes.filter((note) => !note.group).map((note) => note.element),
    preview
      ? h(
          "details",
          { class: "spec-preview" },
          h("summary", { text: spec.preview.summary }),
          preview,
        )
      : null,
    h(
      "div",
      { class: "form-actions" },
      submitButton,
      spec.resetButton
        ? h("button", {
            type: "button",
            text: spec.resetButton.text,
            title: spec.resetButton.title,
            onClick: () => load(spec.reset(values)),
          })
        : null,
    ),
  );

  function update() {
    if (preview) preview.textContent = JSON.stringify(spec.build(values).request, null, 2);
    for (const note of notes) note.update(values);
  }

  function setField(field, value) {
    const edited = withFieldTexts(values, { [field.key]: value });
    values = spec.change ? spec.change(edited, field.key, value, values) : edited;
    clearFieldError(form, field.pointer);
    if (spec.structural(field)) render();
    update();
  }

  function setGrading(rows, { structural }) {
    values = { ...values, grading: rows };
    if (structural) render();
    update();
  }

  function renderGroup(group, fields) {
    const inputs = fields
      .filter((field) => field.group === group.id)
      .map((field) =>
        fieldInput(field, values.fields[field.key], (value) => setField(field, value), {
          disabled: field.enabledBy ? !values.fields[field.enabledBy] : false,
          choices: field.choices,
        }),
      );
    const grading = group.grading ? gradingTable(() => values.grading, setGrading) : null;
    if (inputs.length === 0 && !grading) return null;
    const body = [
      h("div", { class: "field-grid" }, inputs),
      grading,
      notes.filter((note) => note.group === group.id).map((note) => note.element),
      // Messages about the whole group ("/targets: give at least one target") land here.
      spec.groupErrorSlots ? errorSlot(`/${group.id}`) : null,
    ];
    if (group.collapsed)
      return h(
        "details",
        { class: "group", dataset: { group: group.id } },
        h("summary", { text: group.title }),
        body,
      );
    return h(
      "fieldset",
      { class: "group", dataset: { group: group.id } },
      h("legend", { text: group.title }),
      body,
    );
  }

  function render() {
    const fields = spec.fieldsFor(values);
    const open = new Set(
      [...form.querySelectorAll("details.group[open]")].map((d) => d.dataset.group),
    );
    replaceContent(
      groupsHolder,
      ...spec.groups.map((group) => renderGroup(group, fields)).filter(Boolean),
    );
    for (const details of groupsHolder.querySelectorAll("details.group"))
      details.open = open.has(details.dataset.group);
  }

  function load(newValues) {
    values = newValues;
    clearFieldErrors(form, banner);
    render();
    update();
  }

  async function submit(event) {
    event.preventDefault();
    const { request, errors } = spec.build(values);
    if (errors.length > 0) {
      showFieldErrors(form, banner, errors);
      return;
    }
    clearFieldErrors(form, banner);
    submitButton.disabled = true;
    submitButton.textContent = "Submitting…";
    try {
      const { status, body } = await spec.send(request);
      spec.onSubmitted(body.id, { cached: status === 200 });
    } catch (error) {
      // 400: a field is malformed; 422: it is well formed but cannot be run (a porosity this
      // sample does not pack to): either is shown beside the field it names.
      const refused = error instanceof ApiError && (error.status === 400 || error.status === 422);
      const pointer = refused && error.field ? error.field : "/";
      showFieldErrors(form, banner, [{ pointer, message: error.message }]);
    } finally {
      submitButton.disabled = false;
      submitButton.textContent = spec.submitText;
    }
  }

  load(values);
  return { element: form, load };
}

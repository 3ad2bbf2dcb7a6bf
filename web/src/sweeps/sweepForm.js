// The sweep form: a grid or a Latin hypercube over φ_μ and E_p, the packings, the test and its
// sample. It says how many runs the design asks for before it is sent; refusals land on their
// fields as on the other forms.

import { ApiError, submitSweep } from "../api/client.js";
import { clearFieldError, clearFieldErrors, showFieldErrors } from "../form/fieldErrors.js";
import { errorSlot, fieldInput } from "../form/fieldInput.js";
import { h, replaceContent } from "../ui/dom.js";
import { buildSweepRequest, defaultSweepValues, fieldKey, sweepFieldsFor } from "./sweepRequest.js";

export function createSweepForm({ onSubmitted }) {
  let values = defaultSweepValues();
  const banner = h("div", { class: "form-banner", role: "alert", hidden: true });
  const grid = h("div", { class: "field-grid" });
  const count = h("p", { class: "note", role: "status", dataset: { testid: "sweep-count" } });
  const submitButton = h("button", { type: "submit", class: "primary", text: "Start the sweep" });
  const form = h(
    "form",
    {
      class: "sweep-form",
      novalidate: true,
      "aria-label": "sweep",
      onSubmit: (event) => submit(event),
    },
    banner,
    h(
      "fieldset",
      { class: "group" },
      h("legend", { text: "Design and test" }),
      grid,
      errorSlot("/design"),
    ),
    count,
    h("div", { class: "form-actions" }, submitButton),
  );

  const kind = () => values["any:/design/kind"];

  function update() {
    const { runs } = buildSweepRequest(values);
    count.textContent = `${runs} DEM run${runs === 1 ? "" : "s"} (points × packings × confining stresses); identical runs come from the store.`;
  }

  function render() {
    replaceContent(
      grid,
      sweepFieldsFor(kind()).map((field) =>
        fieldInput(
          field,
          values[fieldKey(field)],
          (value) => {
            values = { ...values, [fieldKey(field)]: value };
            clearFieldError(form, field.pointer);
            if (field.pointer === "/design/kind") render();
            update();
          },
          { choices: field.options },
        ),
      ),
    );
    update();
  }

  async function submit(event) {
    event.preventDefault();
    const { request, errors } = buildSweepRequest(values);
    if (errors.length > 0) {
      showFieldErrors(form, banner, errors);
      return;
    }
    clearFieldErrors(form, banner);
    submitButton.disabled = true;
    try {
      const { body } = await submitSweep(request);
      onSubmitted(body.id);
    } catch (error) {
      const pointer =
        error instanceof ApiError && error.status === 400 && error.field ? error.field : "/";
      showFieldErrors(form, banner, [{ pointer, message: error.message }]);
    } finally {
      submitButton.disabled = false;
    }
  }

  render();
  return { element: form };
}

// The calibration form: targets with their definitions and reference stress, tolerances,
// weights, the bounds of the particle parameters (rolling resistance with a word on when it is
// needed), the budget, the test and sample with the study's grading. It shows the JSON it will
// send and puts each refusal (its own parsing, or the server's 400) next to the field it is
// about, as the run form does.

import { ApiError, submitCalibration } from "../api/client.js";
import { clearFieldError, clearFieldErrors, showFieldErrors } from "../form/fieldErrors.js";
import { errorSlot, fieldInput } from "../form/fieldInput.js";
import { gradingTable } from "../form/gradingTable.js";
import { h, replaceContent } from "../ui/dom.js";
import {
  CALIBRATION_FIELDS,
  CALIBRATION_GROUPS,
  SMOOTH_SPHERE_FRICTION_LIMIT_DEG,
  fieldApplies,
  modeOfTest,
} from "./calibrationFields.js";
import {
  buildCalibrationRequest,
  defaultCalibrationValues,
  needsRollingResistance,
  withCalibrationTest,
} from "./requestBuilder.js";

/**
 * @param {{onSubmitted: (id: number) => void}} callbacks
 * @returns {{element: HTMLElement, load: (values) => void}}
 */
export function createCalibrationForm({ onSubmitted }) {
  let values = defaultCalibrationValues("biaxial");
  const banner = h("div", { class: "form-banner", role: "alert", hidden: true });
  const groupsHolder = h("div", { class: "form-groups" });
  const rollingNote = h("p", {
    class: "advice",
    role: "status",
    dataset: { testid: "rolling-note" },
  });
  const preview = h("pre", { class: "spec-json", dataset: { testid: "calibration-json" } });
  const submitButton = h("button", { type: "submit", class: "primary", text: "Calibrate" });
  const form = h(
    "form",
    {
      class: "calibration-form",
      novalidate: true,
      "aria-label": "calibration",
      onSubmit: (event) => submit(event),
    },
    banner,
    groupsHolder,
    h(
      "details",
      { class: "spec-preview" },
      h("summary", { text: "JSON request to send" }),
      preview,
    ),
    h(
      "div",
      { class: "form-actions" },
      submitButton,
      h("button", {
        type: "button",
        text: "Defaults",
        title: "Reset every field to the server's and the study's values",
        onClick: () => load(defaultCalibrationValues(values.fields["/test"])),
      }),
    ),
  );

  function update() {
    preview.textContent = JSON.stringify(buildCalibrationRequest(values).request, null, 2);
    rollingNote.textContent = needsRollingResistance(values, SMOOTH_SPHERE_FRICTION_LIMIT_DEG)
      ? `A peak friction above ${SMOOTH_SPHERE_FRICTION_LIMIT_DEG}° is out of reach of smooth ` +
        "spheres in plane strain: open the rolling resistance bounds (e.g. 0, 0.3), or the " +
        "calibration will report the target unreachable."
      : "";
  }

  function setField(pointer, value) {
    values = { ...values, fields: { ...values.fields, [pointer]: value } };
    clearFieldError(form, pointer);
    if (pointer === "/test") {
      values = withCalibrationTest(values, value);
      render();
    }
    update();
  }

  function setGrading(rows, { structural }) {
    values = { ...values, grading: rows };
    if (structural) render();
    update();
  }

  function renderGroup(group, mode) {
    const fields = CALIBRATION_FIELDS.filter(
      (field) => field.group === group.id && fieldApplies(field, mode),
    );
    const inputs = fields.map((field) =>
      fieldInput(field, values.fields[field.pointer], (value) => setField(field.pointer, value), {
        choices: field.options,
      }),
    );
    const body = [
      h("div", { class: "field-grid" }, inputs),
      group.id === "grading" ? gradingTable(() => values.grading, setGrading) : null,
      group.id === "bounds" ? rollingNote : null,
      // Messages about the whole group ("/targets: give at least one target") land here.
      errorSlot(`/${group.id}`),
    ];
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
    );
  }

  function render() {
    const mode = modeOfTest(values.fields["/test"]);
    const open = new Set(
      [...form.querySelectorAll("details.group[open]")].map((d) => d.dataset.group),
    );
    replaceContent(groupsHolder, ...CALIBRATION_GROUPS.map((group) => renderGroup(group, mode)));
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
    const { request, errors } = buildCalibrationRequest(values);
    if (errors.length > 0) {
      showFieldErrors(form, banner, errors);
      return;
    }
    clearFieldErrors(form, banner);
    submitButton.disabled = true;
    submitButton.textContent = "Submitting…";
    try {
      const { body } = await submitCalibration(request);
      onSubmitted(body.id);
    } catch (error) {
      const refused = error instanceof ApiError && error.status === 400;
      const pointer = refused && error.field ? error.field : "/";
      showFieldErrors(form, banner, [{ pointer, message: error.message }]);
    } finally {
      submitButton.disabled = false;
      submitButton.textContent = "Calibrate";
    }
  }

  load(values);
  return { element: form, load };
}

// The calibration form: targets with their definitions and reference stress, tolerances,
// weights, the bounds of the particle parameters (rolling resistance with a word on when it is
// needed), the budget, the test and sample with the study's grading.

import { submitCalibration } from "../../api/client.js";
import { createRequestForm } from "../../forms/requestForm.js";
import { h } from "../../ui/dom.js";
import {
  CALIBRATION_GROUPS,
  SMOOTH_SPHERE_FRICTION_LIMIT_DEG,
  calibrationFieldsFor,
} from "./calibrationFields.js";
import {
  buildCalibrationRequest,
  defaultCalibrationValues,
  needsRollingResistance,
  withCalibrationTest,
} from "./calibrationRequest.js";

/**
 * @param {{onSubmitted: (id: number) => void}} callbacks
 * @returns {{element: HTMLElement, load: (values) => void}}
 */
export function createCalibrationForm({ onSubmitted }) {
  const rollingNote = h("p", {
    class: "advice",
    role: "status",
    dataset: { testid: "rolling-note" },
  });
  return createRequestForm({
    className: "calibration-form",
    ariaLabel: "calibration",
    submitText: "Calibrate",
    groups: CALIBRATION_GROUPS,
    groupErrorSlots: true,
    fieldsFor: (values) => calibrationFieldsFor(values.fields["/test"]),
    reset: (values) => defaultCalibrationValues(values?.fields["/test"] ?? "biaxial"),
    change: (edited, key, value, before) =>
      key === "/test" ? withCalibrationTest(before, value) : edited,
    structural: (field) => field.pointer === "/test",
    build: buildCalibrationRequest,
    send: submitCalibration,
    onSubmitted,
    preview: { testid: "calibration-json", summary: "JSON request to send" },
    resetButton: {
      text: "Defaults",
      title: "Reset every field to the server's and the study's values",
    },
    notes: [
      {
        group: "bounds",
        element: rollingNote,
        update: (values) => {
          rollingNote.textContent = needsRollingResistance(values, SMOOTH_SPHERE_FRICTION_LIMIT_DEG)
            ? `A peak friction above ${SMOOTH_SPHERE_FRICTION_LIMIT_DEG}° is out of reach of ` +
              "smooth grains in a dense plane-strain sample: open the rolling resistance " +
              "bounds (e.g. 0, 0.3), " +
              "or the calibration will report the target unreachable."
            : "";
        },
      },
    ],
  });
}

// The sweep form: a grid or a Latin hypercube over φ_μ and E_p, the packings, the test and its
// sample. It says how many runs the design asks for before it is sent.

import { submitSweep } from "../../api/client.js";
import { createRequestForm } from "../../forms/requestForm.js";
import { h } from "../../ui/dom.js";
import {
  SWEEP_GROUPS,
  buildSweepRequest,
  defaultSweepValues,
  sweepFieldsFor,
  withSweepEdit,
} from "./sweepFields.js";

export function createSweepForm({ onSubmitted }) {
  const count = h("p", { class: "note", role: "status", dataset: { testid: "sweep-count" } });
  return createRequestForm({
    className: "sweep-form",
    ariaLabel: "sweep",
    submitText: "Start the sweep",
    groups: SWEEP_GROUPS,
    groupErrorSlots: true,
    fieldsFor: (values) => sweepFieldsFor(values.fields["/design/kind"], values.fields["/test"]),
    reset: () => defaultSweepValues(),
    change: (edited, key, value, before) => withSweepEdit(before, key, value),
    structural: (field) => field.pointer === "/design/kind" || field.pointer === "/test",
    build: buildSweepRequest,
    send: submitSweep,
    onSubmitted,
    notes: [
      {
        element: count,
        update: (values) => {
          const { runs } = buildSweepRequest(values);
          count.textContent = `${runs} DEM run${runs === 1 ? "" : "s"} (points × packings × confining stresses); identical runs come from the store.`;
        },
      },
    ],
  });
}

// The soil report form: the shear test at three or more stresses on several packings, the
// oedometer's stages and p_ref, the sample and the grains. It says how many runs the report
// asks for before it is sent.

import { submitSoilReport } from "../../api/client.js";
import { createRequestForm } from "../../forms/requestForm.js";
import { h } from "../../ui/dom.js";
import {
  SOIL_GROUPS,
  buildSoilRequest,
  defaultSoilValues,
  soilFieldsFor,
  withSoilEdit,
} from "./soilFields.js";

export function createSoilForm({ onSubmitted }) {
  const count = h("p", { class: "note", role: "status", dataset: { testid: "soil-count" } });
  return createRequestForm({
    className: "soil-form",
    ariaLabel: "soil report",
    submitText: "Start the soil report",
    groups: SOIL_GROUPS,
    fieldsFor: (values) => soilFieldsFor(values.fields["/test"]),
    reset: () => defaultSoilValues(),
    change: (edited, key, value, before) => withSoilEdit(before, key, value),
    structural: (field) => field.pointer === "/test",
    build: buildSoilRequest,
    send: submitSoilReport,
    onSubmitted,
    preview: { testid: "soil-json", summary: "The request it sends" },
    notes: [
      {
        element: count,
        update: (values) => {
          const { runs } = buildSoilRequest(values);
          count.textContent = `${runs} DEM runs (per packing an oedometer and a shear test per stress); identical runs come from the store.`;
        },
      },
    ],
  });
}

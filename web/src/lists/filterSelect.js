// The select above a list that filters it by one value ("all" is the empty choice), and the
// section that holds a list under its title and filters.

import { h } from "../ui/dom.js";

export function filterSelect(label, options, onChange) {
  return h(
    "label",
    { class: "filter" },
    `${label} `,
    h(
      "select",
      { onChange: (event) => onChange(event.target.value) },
      options.map((option) => h("option", { value: option, text: option || "all" })),
    ),
  );
}

/** The statuses a run, a sweep or a calibration can be in, as the lists filter them. */
export const STATUSES = ["", "queued", "running", "ok", "failed", "cancelled"];

/** A list's section ("aria-label" `label`): a header with its title and filters, then `contents`. */
export function listSection(label, title, filters, ...contents) {
  return h(
    "section",
    { class: "runs-list", "aria-label": label },
    h("div", { class: "list-header" }, h("h2", { text: title }), filters),
    contents,
  );
}

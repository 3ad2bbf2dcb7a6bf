// The grading as an editable table: one row per sieve size, cumulative % passing by mass.
// Cells are named like the spec's array elements (/sample/grading/diameters_mm/3) so that the
// server's complaint about one value lands in its cell.

import {
  GRADING_DIAMETER_POINTER,
  GRADING_PASSING_POINTER,
  STUDY_GRADING,
} from "../contract/labSpec.js";
import { h } from "../ui/dom.js";
import { errorSlot, inputId } from "./fieldInput.js";

function cellInput(pointer, value, onInput, label) {
  return h(
    "td",
    {},
    h("input", {
      type: "text",
      inputmode: "decimal",
      autocomplete: "off",
      id: inputId(pointer),
      name: pointer,
      value,
      "aria-label": label,
      "aria-describedby": `${inputId(pointer)}-error`,
      onInput: (event) => onInput(event.target.value),
    }),
    errorSlot(pointer),
  );
}

/**
 * @param {() => string[][]} currentRows the rows [[diameter_mm, passing_percent]] as text, as
 *   the form holds them now (edits since this table was drawn included)
 * @param {(rows: string[][], {structural: boolean}) => void} onChange structural: rows were
 *   added or removed, so the table must be drawn again
 */
export function gradingTable(currentRows, onChange) {
  const rows = currentRows();
  const copy = () => currentRows().map((row) => [...row]);
  const update = (index, column, text) => {
    const next = copy();
    next[index][column] = text;
    onChange(next, { structural: false });
  };
  const body = rows.map(([diameter, passing], index) =>
    h(
      "tr",
      {},
      cellInput(
        `${GRADING_DIAMETER_POINTER}/${index}`,
        diameter,
        (text) => update(index, 0, text),
        `diameter ${index + 1} (mm)`,
      ),
      cellInput(
        `${GRADING_PASSING_POINTER}/${index}`,
        passing,
        (text) => update(index, 1, text),
        `passing ${index + 1} (%)`,
      ),
      h(
        "td",
        {},
        h("button", {
          type: "button",
          class: "icon",
          title: "Remove this size",
          "aria-label": `remove size ${index + 1}`,
          text: "×",
          onClick: () =>
            onChange(
              copy().filter((_, k) => k !== index),
              { structural: true },
            ),
        }),
      ),
    ),
  );
  return h(
    "div",
    { class: "grading" },
    h(
      "table",
      { class: "grading-table" },
      h(
        "thead",
        {},
        h(
          "tr",
          {},
          h("th", { text: "Diameter d (mm)" }),
          h("th", { text: "Passing (% by mass)" }),
          h("th"),
        ),
      ),
      h("tbody", {}, body),
    ),
    errorSlot(GRADING_DIAMETER_POINTER),
    errorSlot(GRADING_PASSING_POINTER),
    h(
      "div",
      { class: "row-buttons" },
      h("button", {
        type: "button",
        text: "Add size",
        onClick: () => onChange([...copy(), ["", "100"]], { structural: true }),
      }),
      h("button", {
        type: "button",
        text: "Study grading",
        title: "The study's Table 3.2",
        onClick: () =>
          onChange(
            STUDY_GRADING.map((row) => row.map(String)),
            { structural: true },
          ),
      }),
    ),
  );
}

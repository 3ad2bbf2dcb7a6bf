// Tables of reported values: a label with its unit, then the numbers, formatted as the row
// asks. Each value cell carries data-param (and data-stage) so it can be found by name.

import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";

export function formatValue(row, value) {
  return row.decimals !== undefined
    ? formatFixed(value, row.decimals)
    : formatNumber(value, row.digits ?? 3);
}

const labelCell = (row) =>
  h(
    "th",
    { scope: "row" },
    row.label,
    row.unit ? h("span", { class: "unit", text: ` (${row.unit})` }) : null,
  );

/** One row per parameter, one column per stage. */
export function stageTable(rows, stages, columnTitle) {
  return h(
    "table",
    { class: "parameters" },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        h("th", { text: "Parameter" }),
        stages.map((stage, k) => h("th", { text: columnTitle(stage, k) })),
      ),
    ),
    h(
      "tbody",
      {},
      rows.map((row) =>
        h(
          "tr",
          {},
          labelCell(row),
          stages.map((stage, k) =>
            h("td", {
              class: "number",
              dataset: { param: row.key, stage: String(k) },
              text: formatValue(row, row.value(stage)),
            }),
          ),
        ),
      ),
    ),
  );
}

/** One row per parameter with a single value (row.value is the value itself). */
export function valueTable(rows) {
  return h(
    "table",
    { class: "parameters" },
    h(
      "tbody",
      {},
      rows.map((row) =>
        h(
          "tr",
          {},
          labelCell(row),
          h("td", {
            class: "number",
            dataset: { param: row.key },
            text: formatValue(row, row.value),
          }),
        ),
      ),
    ),
  );
}

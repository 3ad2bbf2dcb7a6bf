// The report of an oedometer run: the compression curve in strain (reliable) and in nominal
// void ratio, with the stages whose grains are too soft marked and their warnings listed; the
// indices, the preconsolidation stress and Janbu's law; the stages themselves.

import { lineChart } from "../../charts/lineChart.js";
import {
  oedometerParameterRows,
  oedometricModulusSeries,
} from "../../results/oedometerParameters.js";
import { oedometerPlotSeries } from "../../results/oedometerSeries.js";
import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber, formatPercent } from "../../ui/format.js";
import { packingSummary } from "./packingSummary.js";
import { valueTable } from "./parameterTable.js";

const STAGE_COLUMNS = [
  ["#", (stage, k) => String(k + 1)],
  ["Goal σᵥ (kPa)", (stage) => (Number.isFinite(stage.goal_kPa) ? String(stage.goal_kPa) : "—")],
  ["σᵥ (kPa)", (stage) => formatNumber(stage.stress_kPa, 5)],
  ["ε (%)", (stage) => formatPercent(stage.strain, 3)],
  ["e", (stage) => formatFixed(stage.void_ratio, 4)],
  ["K₀", (stage) => formatFixed(stage.K0, 3)],
  ["Mean overlap (% of r)", (stage) => formatPercent(stage.mean_overlap_ratio, 2)],
  ["Z", (stage) => formatFixed(stage.coordination_number, 2)],
  [
    "",
    (stage) =>
      [stage.unloading ? "unloading" : "", stage.soft_grains ? "too soft" : ""]
        .filter(Boolean)
        .join(", "),
  ],
];

function stagesTable(stages) {
  return h(
    "table",
    { class: "stages" },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        STAGE_COLUMNS.map(([title]) => h("th", { text: title })),
      ),
    ),
    h(
      "tbody",
      {},
      stages.map((stage, k) =>
        h(
          "tr",
          { class: stage.soft_grains ? "soft" : null },
          STAGE_COLUMNS.map(([, value]) => h("td", { class: "number", text: value(stage, k) })),
        ),
      ),
    ),
  );
}

function warnings(result) {
  const list = result.soft_grain_warnings ?? [];
  if (list.length === 0) return null;
  return h(
    "section",
    { class: "warnings-box", dataset: { testid: "soft-grain-warnings" } },
    h("h3", { text: "Grains too soft for these stresses" }),
    h(
      "ul",
      {},
      list.map((text) => h("li", { text })),
    ),
  );
}

/** @returns {HTMLElement} with .destroy() to release its charts */
export function oedometerReport(result) {
  const stages = result.stages ?? [];
  const { strain, voidRatio } = oedometerPlotSeries(result);
  const charts =
    strain.length === 0
      ? []
      : [
          lineChart({
            id: "oed-strain",
            title: "Compression curve: strain against log stress",
            xLabel: "vertical stress σᵥ (kPa, log)",
            yLabel: "vertical strain ε (%)",
            xLog: true,
            yDown: true,
            series: strain,
            note: "red dots: stages where the grains are too soft",
          }),
          lineChart({
            id: "oed-void",
            title: "Void ratio against log stress",
            xLabel: "vertical stress σᵥ (kPa, log)",
            yLabel: "nominal void ratio e",
            xLog: true,
            series: voidRatio,
            note: "e ≤ 0 is not physical: the overlaps of too-soft grains eat the voids",
          }),
          lineChart({
            id: "oed-modulus",
            title: "Oedometric modulus against stress",
            xLabel: "vertical stress σᵥ (kPa, log)",
            yLabel: "E_oed (MPa)",
            xLog: true,
            series: oedometricModulusSeries(result),
          }),
        ];
  const element = h(
    "div",
    { class: "report oedometer-report" },
    packingSummary(result.packing),
    warnings(result),
    charts.length > 0 ? h("div", { class: "charts" }, charts) : null,
    stages.length > 0
      ? h(
          "section",
          {},
          h("h3", { text: "Parameters" }),
          valueTable(oedometerParameterRows(result)),
          result.indices_note ? h("p", { class: "note", text: result.indices_note }) : null,
          result.interpretation_note
            ? h("p", { class: "note", text: result.interpretation_note })
            : null,
        )
      : null,
    stages.length > 0
      ? h(
          "section",
          {},
          h("h3", { text: "Stages" }),
          h("div", { class: "table-scroll" }, stagesTable(stages)),
        )
      : null,
  );
  element.destroy = () => charts.forEach((chart) => chart.destroy());
  return element;
}

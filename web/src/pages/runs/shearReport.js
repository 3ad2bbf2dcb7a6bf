// The report of a biaxial or triaxial run: q–ε1 and εv–ε1 with the fitted models over the
// data, the Mohr circles with their envelopes, the parameters per confining stress, the
// envelope and Janbu's law for the initial modulus.

import { lineChart } from "../../charts/lineChart.js";
import { mohrCoulombSeries } from "../../results/mohrCoulomb.js";
import { envelopeRows, shearParameterRows } from "../../results/shearParameters.js";
import { shearPlotSeries } from "../../results/shearSeries.js";
import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";
import { packingSummary } from "./packingSummary.js";
import { stageTable, valueTable } from "./parameterTable.js";

function envelopeTable(result) {
  const rows = envelopeRows(result);
  if (rows.length === 0) return null;
  return h(
    "table",
    { class: "parameters" },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        ["Envelope", "Friction angle φ (°)", "Cohesion c (kPa)", "R²", "Tests", ""].map((title) =>
          h("th", { text: title }),
        ),
      ),
    ),
    h(
      "tbody",
      {},
      rows.map((row) =>
        h(
          "tr",
          { dataset: { envelope: row.name } },
          h("th", { scope: "row", text: row.name }),
          h("td", {
            class: "number",
            dataset: { param: `envelope_${row.name}_friction_deg` },
            text: formatFixed(row.friction_deg, 1),
          }),
          h("td", {
            class: "number",
            dataset: { param: `envelope_${row.name}_cohesion_kPa` },
            text: formatNumber(row.cohesion_kPa, 3),
          }),
          h("td", { class: "number", text: formatFixed(row.r2, 3) }),
          h("td", { class: "number", text: row.tests ?? "" }),
          h("td", { class: "note", text: row.note }),
        ),
      ),
    ),
  );
}

function janbuTable(janbu) {
  if (!janbu) return null;
  return [
    h("p", {
      class: "law",
      text: `Janbu: ${janbu.law ?? "E_initial / p_a = K (σ₃ / p_a)^n"}, p_a = ${janbu.p_a_kPa ?? 101.325} kPa`,
    }),
    valueTable([
      { key: "janbu_K", label: "Modulus number K", unit: "–", value: janbu.K, digits: 4 },
      { key: "janbu_n", label: "Exponent n", unit: "–", value: janbu.n, decimals: 3 },
      { key: "janbu_r2", label: "R²", unit: "–", value: janbu.r2, decimals: 3 },
    ]),
  ];
}

function stageProblems(stages) {
  const problems = stages
    .map((stage) => {
      const failed = stage.status && stage.status !== "ok";
      const what = [failed ? stage.status : null, stage.reason, stage.interpretation_note];
      return { stage, text: what.filter(Boolean).join(" — ") };
    })
    .filter(({ text }) => text !== "");
  if (problems.length === 0) return null;
  return h(
    "ul",
    { class: "warnings" },
    problems.map(({ stage, text }) =>
      h("li", { text: `σ₃ = ${stage.confining_kPa} kPa: ${text}` }),
    ),
  );
}

function notes(stages) {
  const texts = new Set();
  for (const stage of stages) {
    if (stage.elasticity?.note) texts.add(stage.elasticity.note);
    if (stage.initial_slopes?.note) texts.add(stage.initial_slopes.note);
  }
  if (texts.size === 0) return null;
  return h(
    "details",
    { class: "notes" },
    h("summary", { text: "How the moduli are defined" }),
    [...texts].map((text) => h("p", { text })),
  );
}

/** @returns {HTMLElement} with .destroy() to release its charts */
export function shearReport(result, test) {
  const stages = result.stages ?? [];
  const { deviator, volumetric } = shearPlotSeries(result);
  // A run that failed before shearing has nothing to draw: say so once, in the failure box.
  const charts =
    deviator.length === 0
      ? []
      : [
          lineChart({
            id: "q-e1",
            title: "Deviator stress against axial strain",
            xLabel: "axial strain ε₁ (%)",
            yLabel: "q = σ₁ − σ₃ (kPa)",
            series: deviator,
            note: "solid: measured; dashed: the fitted model",
          }),
          lineChart({
            id: "ev-e1",
            title: "Volumetric strain against axial strain",
            xLabel: "axial strain ε₁ (%)",
            yLabel: "εv (%), compression +",
            series: volumetric,
            note: "negative εv: the sample dilates",
          }),
          lineChart({
            id: "mohr",
            title: "Mohr–Coulomb: peak circles and envelopes",
            xLabel: "normal stress σ (kPa)",
            yLabel: "shear stress τ (kPa)",
            equalAspect: true,
            series: mohrCoulombSeries(result),
            note: "solid black: peak envelope; dashed grey: residual",
          }),
        ];
  const element = h(
    "div",
    { class: "report shear-report" },
    packingSummary(result.packing),
    stageProblems(stages),
    charts.length > 0 ? h("div", { class: "charts" }, charts) : null,
    stages.length > 0
      ? h(
          "section",
          {},
          h("h3", { text: "Parameters per confining stress" }),
          h(
            "div",
            { class: "table-scroll" },
            stageTable(
              shearParameterRows(test),
              stages,
              (stage) => `σ₃ = ${stage.confining_kPa} kPa`,
            ),
          ),
          notes(stages),
        )
      : null,
    result.envelope
      ? h("section", {}, h("h3", { text: "Strength envelope" }), envelopeTable(result))
      : null,
    result.janbu
      ? h(
          "section",
          {},
          h("h3", { text: "Stiffness against confining stress" }),
          janbuTable(result.janbu),
        )
      : null,
  );
  element.destroy = () => charts.forEach((chart) => chart.destroy());
  return element;
}

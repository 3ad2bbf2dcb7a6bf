// A finished calibration's answer: the verdict and its explanation, the parameters with their
// intervals, per target the value asked, predicted and DEM-verified with the tolerance band
// drawn, the verifying runs' curves (each replicate), links to every run and the material.

import { getRun } from "../../api/client.js";
import { lineChart } from "../../charts/lineChart.js";
import { runUrl } from "../../routes.js";
import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";
import {
  PARAMETERS,
  parameterRows,
  sensitivityTable,
  settlingAdvice,
  targetRows,
  verdictOf,
} from "./answerTargets.js";
import { candidatePlot } from "./candidatePlot.js";
import { materialPanel } from "./materialPanel.js";
import { bandLegend, toleranceBand } from "./toleranceBand.js";
import { verificationSeries, verifyingRunIds } from "./verificationSeries.js";
import { scrollingTable } from "../../ui/layout.js";

const OUTCOME_WORDS = {
  converged: "Converged: every target is met within its tolerance on the mean of the replicates.",
  infeasible: "Infeasible: not every target can be met together with these bounds.",
  unsettled:
    "Unsettled: the means may meet the targets, but the packings scatter too much to tell with this budget.",
  budget_exhausted: "Budget exhausted: the runs or minutes ran out before the targets were met.",
  cancelled: "Cancelled: the best answer found before it was stopped.",
  unmeasurable:
    "Unmeasurable: a target's definition gives no value on most runs of this sample; the explanation says which definitions do.",
};

const show = (row, value) =>
  row.decimals !== undefined
    ? formatFixed(value, row.decimals)
    : formatNumber(value, row.digits ?? 3);

function verdict(answer) {
  const paragraphs = String(answer.explanation ?? "")
    .split(/\n+/)
    .filter(Boolean);
  return h(
    "section",
    {
      class: `verdict outcome-${answer.status}`,
      dataset: { testid: "verdict", outcome: answer.status },
    },
    h("h3", { text: OUTCOME_WORDS[answer.status] ?? answer.status }),
    paragraphs.map((text) => h("p", { text })),
    answer.relaxed?.length > 0
      ? h("p", {
          class: "note",
          text: `Given up because they conflict with the rest: ${answer.relaxed.join(", ")}.`,
        })
      : null,
    answer.cached_from
      ? h(
          "p",
          { class: "note" },
          "Answered from ",
          h("a", {
            href: `#/calibrations/${answer.cached_from.calibration_id}`,
            text: `calibration ${answer.cached_from.calibration_id}`,
          }),
          ", an identical request.",
        )
      : null,
    settlingAdvice(answer).map((text) => h("p", { class: "advice", text })),
  );
}

function parameterNote(row) {
  if (row.fixed) return "fixed by its bounds";
  const notes = [];
  if (row.openBelow || row.openAbove)
    notes.push(`the interval reaches the ${row.openBelow ? "lower" : "upper"} bound searched`);
  if (row.pinnedBy) notes.push(`pinned by ${row.pinnedBy}`);
  return notes.join("; ");
}

function parametersTable(answer, request) {
  const rows = parameterRows(answer, request);
  const anyInterval = rows.some((row) => row.interval);
  const anyBest = rows.some((row) => row.best !== null);
  const level = answer.uncertainty?.level;
  const heads = [
    "Parameter",
    "Value",
    anyInterval
      ? `Interval${Number.isFinite(level) ? ` (${Math.round(level * 100)} %)` : ""}`
      : null,
    anyBest ? "Most probable" : null,
    "",
  ].filter((t) => t !== null);
  return h(
    "table",
    { class: "parameters answer-parameters" },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        heads.map((t) => h("th", { text: t })),
      ),
    ),
    h(
      "tbody",
      {},
      rows.map((row) =>
        h(
          "tr",
          { dataset: { parameter: row.name } },
          h(
            "th",
            { scope: "row" },
            row.label,
            h("span", { class: "unit", text: ` (${row.unit})` }),
          ),
          h("td", { class: "number", dataset: { param: row.name }, text: show(row, row.value) }),
          anyInterval
            ? h("td", {
                class: "number",
                dataset: { interval: row.name },
                text: row.interval
                  ? `${show(row, row.interval[0])} – ${show(row, row.interval[1])}`
                  : "—",
              })
            : null,
          anyBest ? h("td", { class: "number", text: show(row, row.best) }) : null,
          h("td", { class: "note", text: parameterNote(row) }),
        ),
      ),
    ),
  );
}

function targetsTable(answer, rows) {
  const heads = [
    "Target",
    "Asked",
    "Predicted",
    "Verified (mean ± sd)",
    "Replicates",
    "Error",
    "Verdict",
  ];
  return h(
    "table",
    { class: "parameters answer-targets", dataset: { testid: "answer-targets" } },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        heads.map((t) => h("th", { text: t })),
      ),
    ),
    h(
      "tbody",
      {},
      rows.map((row) => {
        const verdict = verdictOf(answer, row.name);
        const within = verdict?.settled
          ? verdict.settled === "within"
            ? "within (settled)"
            : verdict.settled === "outside"
              ? "outside (settled)"
              : "unsettled"
          : row.within === true
            ? "within"
            : row.within === false
              ? "missed"
              : "—";
        const words = [
          within,
          row.relaxed ? "given up" : null,
          row.reachable === false ? "out of reach" : null,
        ]
          .filter(Boolean)
          .join(", ");
        const error =
          row.name === "E_MPa" ? `${formatNumber(100 * row.error)} %` : show(row, row.error);
        return h(
          "tr",
          { dataset: { target: row.name, within: String(row.within) } },
          h(
            "th",
            { scope: "row" },
            row.label,
            h("span", { class: "unit", text: ` (${row.unit})` }),
          ),
          h("td", {
            class: "number",
            dataset: { value: "asked" },
            text: `${show(row, row.asked)} ± ${show(row, row.tolerance)}`,
          }),
          h("td", {
            class: "number",
            dataset: { value: "predicted" },
            text: show(row, row.predicted),
          }),
          h("td", {
            class: "number",
            dataset: { value: "verified" },
            text: `${show(row, row.verified)} ± ${show(row, row.scatter)}`,
          }),
          h("td", { class: "number", text: String(row.count) }),
          h("td", { class: "number", text: row.error === null ? "—" : error }),
          h("td", { class: `verdict-cell ${row.within ? "ok" : "miss"}`, text: words }),
        );
      }),
    ),
  );
}

function sensitivitySection(answer) {
  const table = sensitivityTable(answer);
  if (!table) return null;
  const label = (name) => PARAMETERS.find((p) => p.name === name)?.label ?? name;
  return h(
    "section",
    { dataset: { testid: "sensitivities" } },
    h("h3", { text: "How much each parameter pins each target" }),
    h("p", {
      class: "note",
      text:
        "Tolerances the target moves per step of the parameter (1° of friction, 10 % of E_p, " +
        "0.01 of ν_p and μ_r): 1 or more pins the parameter to within a step.",
    }),
    scrollingTable(
      { class: "parameters" },
      ["Target", ...table.parameters.map((p) => label(p))],
      h(
        "tbody",
        {},
        table.rows.map((row) =>
          h(
            "tr",
            {},
            h("th", { scope: "row", text: row.target }),
            row.cells.map((cell) =>
              h("td", {
                class: "number",
                title:
                  cell.derivative !== null
                    ? `${formatNumber(cell.derivative)} ${cell.unit ?? ""}`
                    : null,
                text: formatNumber(cell.value),
              }),
            ),
          ),
        ),
      ),
    ),
  );
}

function evidenceSection(answer) {
  const evidence = Array.isArray(answer.evidence) ? answer.evidence : [];
  if (evidence.length === 0) return null;
  const targets = [...new Set(evidence.flatMap((e) => Object.keys(e.targets ?? {})))];
  return h(
    "section",
    { dataset: { testid: "evidence" } },
    h("h3", { text: "The nearest verified candidates" }),
    scrollingTable(
      { class: "parameters" },
      ["φ_μ (°)", "E_p (MPa)", "Replicates", ...targets],
      h(
        "tbody",
        {},
        evidence.map((e) =>
          h(
            "tr",
            {},
            h("td", { class: "number", text: formatFixed(e.parameters?.friction_deg, 2) }),
            h("td", { class: "number", text: formatNumber(e.parameters?.E_MPa, 4) }),
            h("td", { class: "number", text: String(e.replicates ?? "—") }),
            targets.map((t) =>
              h("td", {
                class: "number",
                text: `${formatNumber(e.targets?.[t]?.mean)} (${e.targets?.[t]?.settled ?? "—"})`,
              }),
            ),
          ),
        ),
      ),
    ),
  );
}

function runLinks(answer) {
  const ids = [...new Set(answer.run_ids ?? [])];
  if (ids.length === 0) return null;
  return h(
    "section",
    { class: "run-links" },
    h("h3", { text: `Its DEM runs (${ids.length})` }),
    h(
      "p",
      { class: "links" },
      ids.map((id) => h("a", { href: runUrl(id), text: `#${id}` })),
    ),
  );
}

/** @returns {HTMLElement} with .destroy() to release its charts */
export function answerView(calibration) {
  const { answer, request } = calibration;
  const rows = targetRows(answer, request);
  const curvesHolder = h(
    "div",
    { class: "charts", dataset: { testid: "verification-curves" } },
    h("p", { class: "empty", text: "Loading the verifying runs…" }),
  );
  const charts = [];
  const element = h(
    "div",
    { class: "answer" },
    verdict(answer),
    h("section", {}, h("h3", { text: "Particle parameters" }), parametersTable(answer, request)),
    h(
      "section",
      {},
      h("h3", { text: "Targets: asked, predicted, verified by DEM" }),
      h("div", { class: "table-scroll" }, targetsTable(answer, rows)),
      h("div", { class: "bands" }, rows.map(toleranceBand)),
      bandLegend(),
    ),
    sensitivitySection(answer),
    evidenceSection(answer),
    h("section", {}, h("h3", { text: "The verifying runs, each replicate" }), curvesHolder),
    candidatePlot(calibration.progress?.candidates ?? [], request?.bounds, answer.parameters),
    runLinks(answer),
    materialPanel(calibration.id),
  );
  let destroyed = false;

  (async () => {
    const ids = verifyingRunIds(calibration.progress?.candidates, answer.parameters);
    if (ids.length === 0) {
      curvesHolder.replaceChildren(
        h("p", { class: "empty", text: "No verifying run is recorded for this answer." }),
      );
      return;
    }
    const runs = await Promise.all(ids.map((id) => getRun(id).catch(() => null)));
    if (destroyed) return;
    const series = verificationSeries(runs.filter(Boolean), request?.targets?.friction_deg);
    curvesHolder.replaceChildren(
      ...[
        lineChart({
          id: "verification-q-e1",
          title: "Deviator stress against axial strain",
          xLabel: "axial strain ε₁ (%)",
          yLabel: "q = σ₁ − σ₃ (kPa)",
          series: series.deviator,
          note: "one colour per replicate packing; dashed: its fitted model",
        }),
        lineChart({
          id: "verification-ev-e1",
          title: "Volumetric strain against axial strain",
          xLabel: "axial strain ε₁ (%)",
          yLabel: "εv (%), compression +",
          series: series.volumetric,
          note: "negative εv: the sample dilates",
        }),
        lineChart({
          id: "verification-mohr",
          title: "Mohr circles at peak",
          xLabel: "normal stress σ (kPa)",
          yLabel: "shear stress τ (kPa)",
          equalAspect: true,
          series: series.mohr,
          note: "solid black: the envelope of the target friction angle (c = 0)",
        }),
      ].map((chart) => {
        charts.push(chart);
        return chart;
      }),
    );
  })();

  element.destroy = () => {
    destroyed = true;
    charts.forEach((chart) => chart.destroy());
  };
  return element;
}

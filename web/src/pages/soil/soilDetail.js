// One soil report: its runs as they finish (polled while it runs), then the Hardening Soil
// parameters with their standard errors, the fits drawn over the per-stress readings of every
// packing, what the report could not read, and the downloads (the report as JSON, its table as
// CSV and as PLAXIS's dialog names it).

import {
  cancelSoilReport,
  getSoilReport,
  getSoilReportExport,
  isActive,
} from "../../api/client.js";
import { lineChart } from "../../charts/lineChart.js";
import { e50Plot, envelopePlot, parameterRows } from "../../results/soilReport.js";
import { runUrl } from "../../routes.js";
import { h, replaceContent } from "../../ui/dom.js";
import { downloadText } from "../../ui/download.js";
import { MISSING, formatNumber, formatTime } from "../../ui/format.js";
import { createPolledPage } from "../../ui/polledPage.js";
import { statusBadge } from "../../ui/status.js";

/** "30.0 ± 1.73" (mean ± standard error), or the mean alone where there is no SE. */
export function meanWithError(row) {
  if (!Number.isFinite(row.mean)) return MISSING;
  return Number.isFinite(row.se)
    ? `${formatNumber(row.mean)} ± ${formatNumber(row.se)}`
    : formatNumber(row.mean);
}

function parameterTable(report) {
  return h(
    "table",
    { class: "parameters", dataset: { testid: "soil-parameters" } },
    h(
      "thead",
      {},
      h(
        "tr",
        {},
        ["Parameter", "Mean ± SE", "Unit", "SD", "Packings", "What"].map((text) =>
          h("th", { text }),
        ),
      ),
    ),
    h(
      "tbody",
      {},
      parameterRows(report).map((row) =>
        h(
          "tr",
          { dataset: { parameter: row.key } },
          h("td", { text: row.symbol }),
          h("td", { class: "number", dataset: { value: "mean" }, text: meanWithError(row) }),
          h("td", { text: row.unit }),
          h("td", { class: "number", text: formatNumber(row.sd) }),
          h("td", { class: "number", text: String(row.packings) }),
          h("td", { class: "note", text: row.what }),
        ),
      ),
    ),
  );
}

function downloads(id, report) {
  const status = h("span", { class: "copy-status", role: "status" });
  const save = (format) => async () => {
    try {
      const table = await getSoilReportExport(id, format);
      downloadText(table.filename, table.text, table.media_type);
      status.textContent = `saved ${table.filename}`;
    } catch (error) {
      status.textContent = error.message;
    }
  };
  return h(
    "p",
    { class: "downloads", dataset: { testid: "soil-downloads" } },
    h("button", {
      type: "button",
      dataset: { format: "json" },
      text: "Report (JSON)",
      onClick: () =>
        downloadText(
          `soil-report-${id}.json`,
          `${JSON.stringify(report, null, 2)}\n`,
          "application/json",
        ),
    }),
    h("button", {
      type: "button",
      dataset: { format: "csv" },
      text: "Parameters (CSV)",
      onClick: save("csv"),
    }),
    h("button", {
      type: "button",
      dataset: { format: "plaxis" },
      text: "PLAXIS Hardening Soil table",
      onClick: save("plaxis"),
    }),
    status,
  );
}

export function createSoilReportDetail(id) {
  const header = h("div", { class: "run-header" });
  const runsHolder = h("div", { class: "sweep-runs" });
  const reportHolder = h("div", { class: "soil-report", dataset: { testid: "soil-report" } });
  let shownKey = null;
  let charts = [];

  function renderRuns(soil) {
    const p = soil.progress ?? {};
    replaceContent(
      runsHolder,
      h(
        "div",
        { class: "progress" },
        h("progress", {
          max: String(p.runs_total ?? 0),
          value: String(p.runs_done ?? 0),
          "aria-label": "runs finished",
        }),
        h("span", {
          class: "progress-text",
          dataset: { testid: "soil-progress" },
          text: `${p.runs_done ?? 0} of ${p.runs_total ?? 0} runs finished (${p.ok ?? 0} ok, ${p.failed ?? 0} failed, ${p.running ?? 0} running, ${p.queued ?? 0} queued)`,
        }),
      ),
      isActive(soil.status)
        ? h("button", {
            type: "button",
            class: "danger",
            text: "Cancel the report",
            onClick: async () => {
              await cancelSoilReport(id).catch(() => {});
              page.poke();
            },
          })
        : null,
      h(
        "details",
        { class: "notes" },
        h("summary", { text: `Runs (${soil.runs?.length ?? 0})` }),
        h(
          "p",
          { class: "links" },
          (soil.runs ?? []).map((run) =>
            h("a", {
              href: runUrl(run.run_id),
              dataset: { status: run.status },
              title: `${run.test}${run.confining_kPa === null ? "" : ` at σ3 ${run.confining_kPa} kPa`}, seed ${run.seed}: ${run.status}${run.from_cache ? " (from the store)" : ""}`,
              text: `#${run.run_id}`,
            }),
          ),
        ),
      ),
    );
  }

  function renderReport(soil) {
    const key = `${soil.status}|${soil.report ? "report" : "none"}`;
    if (key === shownKey) return;
    shownKey = key;
    charts.forEach((chart) => chart.destroy());
    charts = [];
    const report = soil.report;
    if (!report) {
      replaceContent(
        reportHolder,
        h("p", {
          class: "empty",
          text: isActive(soil.status)
            ? "Read when the runs have ended."
            : `No report: ${soil.reason ?? soil.status}.`,
        }),
      );
      return;
    }
    charts = [lineChart(e50Plot(report)), lineChart(envelopePlot(report))];
    replaceContent(
      reportHolder,
      h(
        "p",
        { class: "note" },
        `${report.status === "partial" ? "Partial: " : ""}${report.seeds?.length ?? 0} packings (seeds ${(report.seeds ?? []).join(", ")}), ${report.test}, p_ref ${report.p_ref_kPa} kPa; ${report.runs_from_cache ?? 0} of ${report.runs?.length ?? 0} runs came from the store.`,
      ),
      parameterTable(report),
      report.plane_strain ? h("p", { class: "note", text: report.plane_strain }) : null,
      report.problems?.length
        ? h(
            "ul",
            { class: "problems", dataset: { testid: "soil-problems" } },
            report.problems.map((problem) => h("li", { text: problem })),
          )
        : null,
      downloads(id, report),
      h("div", { class: "charts" }, charts),
    );
  }

  function showSoilReport(soil) {
    replaceContent(
      header,
      h("h2", {}, `Soil report ${soil.id} `, statusBadge(soil.status)),
      h(
        "dl",
        { class: "facts" },
        h("dt", { text: "Created" }),
        h("dd", { text: formatTime(soil.created_at) }),
        h("dt", { text: "Finished" }),
        h("dd", { text: formatTime(soil.finished_at) }),
      ),
    );
    renderRuns(soil);
    renderReport(soil);
  }

  const page = createPolledPage({
    name: "Soil report",
    id,
    section: { class: "run-page soil-page", dataset: { soilReportId: String(id) } },
    back: { href: "#/soil", text: "← Soil reports" },
    header,
    body: [runsHolder, h("h3", { text: "Hardening Soil parameters" }), reportHolder],
    load: getSoilReport,
    show: showSoilReport,
    destroy: () => charts.forEach((chart) => chart.destroy()),
  });
  return page;
}

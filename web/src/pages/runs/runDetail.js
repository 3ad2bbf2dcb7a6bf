// One run: its status and progress (polled every second until it ends), why it failed if it
// did, its report (plots and parameters) and downloads of its result and curves.

import { cancelRun, getRun, isActive } from "../../api/client.js";
import { curvesCsv } from "../../results/curvesCsv.js";
import { progressBar, statusBadge } from "../../ui/status.js";
import { summariseSpec } from "../../lists/specSummary.js";
import { h, replaceContent } from "../../ui/dom.js";
import { downloadText } from "../../ui/download.js";
import { formatDuration, formatTime } from "../../ui/format.js";
import { createPolledPage } from "../../ui/polledPage.js";
import { oedometerReport } from "./oedometerReport.js";
import { packingSummary } from "./packingSummary.js";
import { shearReport } from "./shearReport.js";

function report(run) {
  const { result } = run;
  if (!result) return null;
  const test = result.test ?? run.kind;
  if (test === "biaxial" || test === "triaxial") return shearReport(result, test);
  if (test === "oedometer") return oedometerReport(result);
  const element = h("div", { class: "report" }, packingSummary(result.packing));
  element.destroy = () => {};
  return element;
}

function timeline(run) {
  const facts = [
    ["Created", formatTime(run.created_at)],
    ["Started", formatTime(run.started_at)],
    ["Finished", formatTime(run.finished_at)],
    ["Took", formatDuration(run.wall_seconds)],
    ["Engine", run.engine_version ?? "—"],
  ];
  if (run.attempts > 1) facts.push(["Attempts", String(run.attempts)]);
  return h(
    "dl",
    { class: "facts" },
    facts.map(([term, value]) => [h("dt", { text: term }), h("dd", { text: value })]),
  );
}

function failure(run) {
  const reasons = [...new Set([run.reason, run.result?.reason].filter(Boolean))];
  if (run.status !== "failed" && run.status !== "cancelled" && reasons.length === 0) return null;
  return h(
    "div",
    { class: `failure status-${run.status}`, role: "alert", dataset: { testid: "run-reason" } },
    h("strong", { text: run.status === "cancelled" ? "Cancelled" : "Failed" }),
    reasons.length > 0
      ? reasons.map((reason) => h("p", { text: reason }))
      : h("p", { text: "no reason was given" }),
    run.result?.stages?.length > 0
      ? h("p", { class: "note", text: "What the run reached before it stopped is shown below." })
      : null,
  );
}

/**
 * @param {number} id
 * @param {{onEditSpec: (spec: object) => void}} callbacks
 * @returns {{element: HTMLElement, stop: () => void}}
 */
export function createRunDetail(id, { onEditSpec }) {
  const header = h("div", { class: "run-header" });
  const reportHolder = h("div", { class: "report-holder" });
  let shownKey = null;
  let shownReport = null;
  let latest = null;

  function actions(run) {
    const buttons = [];
    if (isActive(run.status)) {
      buttons.push(
        h("button", {
          type: "button",
          class: "cancel",
          text: run.cancel_requested ? "Cancelling…" : "Cancel",
          disabled: run.cancel_requested,
          onClick: async (event) => {
            event.target.disabled = true;
            await cancelRun(id).catch(() => {});
            page.poke();
          },
        }),
      );
    }
    if (run.spec)
      buttons.push(
        h("button", {
          type: "button",
          text: "Edit as a new run",
          onClick: () => onEditSpec(run.spec),
        }),
      );
    if (run.result) {
      const stem = `graincal-run-${id}-${run.kind}`;
      buttons.push(
        h("button", {
          type: "button",
          text: "Download result (JSON)",
          onClick: () =>
            downloadText(
              `${stem}.json`,
              JSON.stringify(latest.result, null, 2),
              "application/json",
            ),
        }),
      );
      if (curvesCsv(run.result, run.kind)) {
        buttons.push(
          h("button", {
            type: "button",
            text: "Download curves (CSV)",
            onClick: () =>
              downloadText(`${stem}-curves.csv`, curvesCsv(latest.result, latest.kind), "text/csv"),
          }),
        );
      }
    }
    return h("div", { class: "run-actions" }, buttons);
  }

  function renderHeader(run) {
    replaceContent(
      header,
      h("h2", {}, `Run ${run.id} · ${run.kind} `, statusBadge(run.status)),
      h("p", { class: "spec-summary", text: summariseSpec(run.spec) }),
      isActive(run.status) ? progressBar(run) : null,
      timeline(run),
      failure(run),
      actions(run),
    );
  }

  // Plots are drawn again only when there is something new to draw, not at every poll.
  function renderReport(run) {
    const key = `${run.status}|${run.finished_at ?? ""}|${run.result ? "result" : ""}`;
    if (key === shownKey) return;
    shownKey = key;
    shownReport?.destroy();
    shownReport = report(run);
    replaceContent(
      reportHolder,
      shownReport ??
        h("p", {
          class: "empty",
          text: isActive(run.status)
            ? "The plots appear when the run has finished."
            : "This run has no result.",
        }),
    );
  }

  const page = createPolledPage({
    name: "Run",
    id,
    section: { class: "run-page", dataset: { runId: String(id) } },
    back: { href: "#/runs", text: "← Single runs" },
    header,
    body: [reportHolder],
    load: async (one) => (latest = await getRun(one)),
    show: (run) => {
      renderHeader(run);
      renderReport(run);
    },
    destroy: () => shownReport?.destroy(),
  });
  return page;
}

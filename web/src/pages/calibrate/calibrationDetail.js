// One calibration: while it runs, its phase, the DEM runs done of the budget, the best error so
// far and the candidates tried (polled every second, no reload needed), with a cancel button;
// once it has finished, its answer (answerView.js) and downloads of it as JSON and CSV.

import { cancelCalibration, getCalibration, isActive } from "../../api/client.js";
import { statusBadge } from "../../ui/status.js";
import { h, replaceContent } from "../../ui/dom.js";
import { downloadText } from "../../ui/download.js";
import { MISSING, formatDuration, formatNumber, formatTime } from "../../ui/format.js";
import { createPolledPage } from "../../ui/polledPage.js";
import { answerCsv } from "./answerCsv.js";
import { answerView } from "./answerView.js";
import { candidatePlot } from "./candidatePlot.js";
import { summariseTargets } from "../../lists/targetSummary.js";

function progressView(calibration) {
  const progress = calibration.progress ?? {};
  const budget = calibration.request?.budget ?? {};
  const maxRuns = budget.max_runs ?? 60;
  const done = progress.runs_done ?? 0;
  const started = calibration.started_at ? new Date(calibration.started_at).getTime() : null;
  const elapsed = started ? (Date.now() - started) / 1000 : null;
  const step = progress.step_runs;
  return h(
    "section",
    { class: "calibration-progress", dataset: { testid: "calibration-progress" } },
    h(
      "dl",
      { class: "facts" },
      h("dt", { text: "Phase" }),
      h("dd", {
        dataset: { value: "phase" },
        text:
          calibration.status === "queued"
            ? "waiting for a study thread"
            : (progress.phase ?? "starting"),
      }),
      h("dt", { text: "DEM runs" }),
      h(
        "dd",
        { dataset: { value: "runs" } },
        h("progress", {
          max: String(maxRuns),
          value: String(Math.min(done, maxRuns)),
          "aria-label": "DEM runs done of the budget",
        }),
        ` ${done} of ${maxRuns}`,
        step ? ` · this step ${step.finished} of ${step.total} finished` : "",
      ),
      h("dt", { text: "Best error so far" }),
      h("dd", {
        dataset: { value: "best-error" },
        text: Number.isFinite(progress.best_error)
          ? `${formatNumber(progress.best_error)} (≤ 1: every target within tolerance)`
          : "none verified yet",
      }),
      h("dt", { text: "Time" }),
      h("dd", {
        text: `${elapsed === null ? MISSING : formatDuration(elapsed)} of ${budget.max_minutes ?? 15} min`,
      }),
    ),
    candidatePlot(progress.candidates ?? [], calibration.request?.bounds),
  );
}

/**
 * @param {number} id
 * @param {{onEditRequest: (request: object) => void}} callbacks
 * @returns {{element: HTMLElement, stop: () => void}}
 */
export function createCalibrationDetail(id, { onEditRequest }) {
  const header = h("div", { class: "run-header" });
  const body = h("div", { class: "calibration-body" });
  let latest = null;
  let shownKey = null;
  let shownAnswer = null;

  function actions(calibration) {
    const buttons = [];
    if (isActive(calibration.status)) {
      buttons.push(
        h("button", {
          type: "button",
          class: "cancel",
          text: "Cancel",
          onClick: async (event) => {
            event.target.disabled = true;
            event.target.textContent = "Cancelling…";
            await cancelCalibration(id).catch(() => {});
            page.poke();
          },
        }),
      );
    }
    buttons.push(
      h("button", {
        type: "button",
        text: "Edit as a new calibration",
        onClick: () => onEditRequest(latest.request),
      }),
    );
    if (calibration.answer) {
      const stem = `graincal-calibration-${id}`;
      buttons.push(
        h("button", {
          type: "button",
          text: "Download answer (JSON)",
          onClick: () =>
            downloadText(`${stem}.json`, JSON.stringify(latest, null, 2), "application/json"),
        }),
        h("button", {
          type: "button",
          text: "Download answer (CSV)",
          onClick: () =>
            downloadText(`${stem}.csv`, answerCsv(latest.answer, latest.request), "text/csv"),
        }),
      );
    }
    return h("div", { class: "run-actions" }, buttons);
  }

  function renderHeader(calibration) {
    const outcome = calibration.answer?.status;
    replaceContent(
      header,
      h(
        "h2",
        {},
        `Calibration ${calibration.id} `,
        statusBadge(calibration.status),
        outcome
          ? h("span", { class: `badge outcome-${outcome}`, dataset: { outcome }, text: outcome })
          : null,
      ),
      h("p", { class: "spec-summary", text: summariseTargets(calibration.request) }),
      h(
        "dl",
        { class: "facts" },
        [
          ["Created", formatTime(calibration.created_at)],
          ["Started", formatTime(calibration.started_at)],
          ["Finished", formatTime(calibration.finished_at)],
          ["Took", formatDuration(calibration.answer?.wall_seconds)],
          ["New DEM runs", calibration.answer ? String(calibration.answer.runs_used) : MISSING],
          [
            "From the store",
            calibration.answer ? String(calibration.answer.runs_from_cache) : MISSING,
          ],
        ].map(([term, value]) => [h("dt", { text: term }), h("dd", { text: value })]),
      ),
      calibration.reason
        ? h(
            "div",
            {
              class: `failure status-${calibration.status}`,
              role: "alert",
              dataset: { testid: "calibration-reason" },
            },
            h("p", { text: calibration.reason }),
          )
        : null,
      actions(calibration),
    );
  }

  function renderBody(calibration) {
    if (calibration.answer) {
      const key = `${calibration.status}|${calibration.finished_at}`;
      if (key === shownKey) return;
      shownKey = key;
      shownAnswer?.destroy();
      shownAnswer = answerView(calibration);
      replaceContent(body, shownAnswer);
      return;
    }
    shownKey = null;
    replaceContent(
      body,
      isActive(calibration.status)
        ? progressView(calibration)
        : h("p", { class: "empty", text: "This calibration ended without an answer." }),
    );
  }

  const page = createPolledPage({
    name: "Calibration",
    id,
    section: { class: "run-page calibration-page", dataset: { calibrationId: String(id) } },
    back: { href: "#/", text: "← New calibration" },
    header,
    body: [body],
    load: async (one) => (latest = await getCalibration(one)),
    show: (calibration) => {
      renderHeader(calibration);
      renderBody(calibration);
    },
    destroy: () => shownAnswer?.destroy(),
  });
  return page;
}

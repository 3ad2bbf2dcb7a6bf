// pages/history/ owns the history (#/history, this module): calibrations, sweeps and runs
// from the store. It may import the shared folders; never another page.
//
// What the store holds: the calibrations (filtered by status, outcome or words of their
// targets), the sweeps and the runs, newest first, each opening its own page by URL.

import { listCalibrations, listSweeps } from "../../api/client.js";
import { summariseTargets } from "../../lists/targetSummary.js";
import { filterSelect, listSection, STATUSES } from "../../lists/filterSelect.js";
import { sweepsTable } from "../../lists/sweepsTable.js";
import { calibrationUrl } from "../../routes.js";
import { createRunsList } from "../../lists/runsList.js";
import { statusBadge } from "../../ui/status.js";
import { h, replaceContent } from "../../ui/dom.js";
import { formatTime } from "../../ui/format.js";
import { scrollingTable } from "../../ui/layout.js";
import { Poller } from "../../ui/poller.js";

const OUTCOMES = [
  "",
  "converged",
  "infeasible",
  "unsettled",
  "budget_exhausted",
  "cancelled",
  "unmeasurable",
];

/** Calibrations as the history lists them, filtered on the page (pure). */
export function filterCalibrations(items, { outcome = "", words = "" } = {}) {
  const needle = words.trim().toLowerCase();
  return items.filter(
    (c) =>
      (!outcome || c.outcome === outcome) &&
      (!needle ||
        summariseTargets(c.request).toLowerCase().includes(needle) ||
        String(c.id) === needle),
  );
}

export function createHistoryPage() {
  const filter = { status: "", outcome: "", words: "" };
  const calibrationsBody = h("tbody");
  const sweeps = sweepsTable();
  const runsList = createRunsList();
  let sweepStatus = "";

  const element = h(
    "div",
    { class: "history" },
    listSection(
      "calibrations",
      "Calibrations",
      [
        filterSelect("status", STATUSES, (value) => {
          filter.status = value;
          poller.poke();
        }),
        filterSelect("outcome", OUTCOMES, (value) => {
          filter.outcome = value;
          poller.poke();
        }),
        h(
          "label",
          { class: "filter" },
          "targets ",
          h("input", {
            type: "search",
            "aria-label": "filter calibrations by their targets",
            placeholder: "e.g. E50",
            onInput: (event) => {
              filter.words = event.target.value;
              poller.poke();
            },
          }),
        ),
      ],
      scrollingTable(
        { dataset: { testid: "history-calibrations" } },
        ["#", "Targets", "Status", "Outcome", "Created"],
        calibrationsBody,
      ),
    ),
    listSection(
      "sweeps",
      "Sweeps",
      [
        filterSelect("status", STATUSES, (value) => {
          sweepStatus = value;
          poller.poke();
        }),
      ],
      sweeps.element,
    ),
    runsList.element,
  );

  async function refresh() {
    const [calibrations, sweepPage] = await Promise.all([
      listCalibrations({ status: filter.status, limit: 100 }),
      listSweeps({ limit: 100 }),
    ]);
    const shown = filterCalibrations(calibrations.items ?? [], filter);
    replaceContent(
      calibrationsBody,
      shown.length
        ? shown.map((c) =>
            h(
              "tr",
              { dataset: { calibrationId: String(c.id), status: c.status } },
              h("td", {}, h("a", { href: calibrationUrl(c.id), text: String(c.id) })),
              h(
                "td",
                {},
                h("a", { href: calibrationUrl(c.id), text: summariseTargets(c.request) }),
              ),
              h("td", {}, statusBadge(c.status)),
              h("td", { text: c.outcome ?? "—" }),
              h("td", { class: "nowrap", text: formatTime(c.created_at) }),
            ),
          )
        : h("tr", {}, h("td", { colspan: "5", class: "empty", text: "No calibrations match." })),
    );
    const sweepItems = (sweepPage.items ?? []).filter(
      (s) => !sweepStatus || s.status === sweepStatus,
    );
    sweeps.show(sweepItems, "No sweeps match.");
    return [...(calibrations.items ?? []), ...(sweepPage.items ?? [])].some(
      (item) => item.status === "queued" || item.status === "running",
    );
  }

  const poller = new Poller(refresh, { activeMs: 2000, idleMs: 10000 });
  poller.start();
  runsList.start();
  return {
    element,
    stop() {
      poller.stop();
      runsList.stop();
    },
  };
}

// lists/ owns the lists more than one page shows: the runs, the sweeps table, the filters above
// them and the one-line summaries of a spec or a calibration's targets. It may import api/,
// ui/, routes.js; never a page.
//
// The runs, newest first: status, kind, progress while running, when it was made, how long it
// took, and a cancel button for those still queued or running. It polls every second while
// something is active and every ten seconds otherwise.

import { cancelRun, isActive, listRuns } from "../api/client.js";
import { summariseSpec } from "./specSummary.js";
import { h } from "../ui/dom.js";
import { STATUSES, filterSelect, listSection } from "./filterSelect.js";
import { formatDuration, formatTime } from "../ui/format.js";
import { Poller } from "../ui/poller.js";
import { progressBar, statusBadge } from "../ui/status.js";

const PAGE_SIZE = 20;
const KINDS = ["", "biaxial", "triaxial", "oedometer", "packing"];

export function createRunsList() {
  const filter = { status: "", kind: "", offset: 0 };
  const body = h("tbody");
  const pageInfo = h("span", { class: "page-info" });
  const message = h("p", { class: "list-message", role: "status" });
  const newer = h("button", { type: "button", text: "Newer", onClick: () => page(-PAGE_SIZE) });
  const older = h("button", { type: "button", text: "Older", onClick: () => page(PAGE_SIZE) });
  const poller = new Poller(refresh, { activeMs: 1000, idleMs: 10000 });

  const element = listSection(
    "runs",
    "Runs",
    [
      filterSelect("status", STATUSES, (value) => setFilter({ status: value })),
      filterSelect("test", KINDS, (value) => setFilter({ kind: value })),
    ],
    message,
    h(
      "table",
      { class: "runs-table" },
      h(
        "thead",
        {},
        h(
          "tr",
          {},
          ["#", "Test", "Status", "Created", "Took", ""].map((title) => h("th", { text: title })),
        ),
      ),
      body,
    ),
    h("div", { class: "pager" }, newer, pageInfo, older),
  );

  function setFilter(change) {
    Object.assign(filter, change, { offset: 0 });
    poller.poke();
  }

  function page(step) {
    filter.offset = Math.max(0, filter.offset + step);
    poller.poke();
  }

  async function cancel(run, button) {
    button.disabled = true;
    try {
      await cancelRun(run.id);
    } catch (error) {
      message.textContent = `Run ${run.id}: ${error.message}`;
    }
    poller.poke();
  }

  function row(run) {
    const active = isActive(run.status);
    return h(
      "tr",
      { dataset: { runId: String(run.id), status: run.status } },
      h("td", {}, h("a", { href: `#/runs/${run.id}`, text: String(run.id) })),
      h(
        "td",
        {},
        h("a", { href: `#/runs/${run.id}`, text: run.kind }),
        h("div", { class: "spec-summary", text: summariseSpec(run.spec) }),
      ),
      h("td", {}, statusBadge(run.status), run.status === "running" ? progressBar(run) : null),
      h("td", { class: "nowrap", text: formatTime(run.created_at) }),
      h("td", { class: "nowrap", text: active ? "" : formatDuration(run.wall_seconds) }),
      h(
        "td",
        {},
        active
          ? h("button", {
              type: "button",
              class: "cancel",
              text: run.cancel_requested ? "Cancelling…" : "Cancel",
              disabled: run.cancel_requested,
              onClick: (event) => cancel(run, event.target),
            })
          : null,
      ),
    );
  }

  async function refresh() {
    let runs;
    try {
      runs = await listRuns({ ...filter, limit: PAGE_SIZE });
      if (message.dataset.kind === "unreachable") message.textContent = "";
      delete message.dataset.kind;
    } catch (error) {
      message.textContent = `Cannot list the runs: ${error.message}`;
      message.dataset.kind = "unreachable";
      return false;
    }
    const items = runs.items ?? [];
    body.replaceChildren(
      ...(items.length > 0
        ? items.map(row)
        : [h("tr", {}, h("td", { colspan: "6", class: "empty", text: "No runs yet." }))]),
    );
    const total = runs.total ?? items.length;
    pageInfo.textContent =
      total === 0 ? "" : `${filter.offset + 1}–${filter.offset + items.length} of ${total}`;
    newer.disabled = filter.offset === 0;
    older.disabled = filter.offset + items.length >= total;
    return items.some((run) => isActive(run.status));
  }

  return {
    element,
    start: () => poller.start(),
    stop: () => poller.stop(),
  };
}

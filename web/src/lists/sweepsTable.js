// The sweeps as a table: number (opening the sweep), status, runs done of all, when made.

import { sweepUrl } from "../routes.js";
import { h, replaceContent } from "../ui/dom.js";
import { formatTime } from "../ui/format.js";
import { scrollingTable } from "../ui/layout.js";
import { statusBadge } from "../ui/status.js";

export function sweepsTable() {
  const body = h("tbody");
  const element = scrollingTable({}, ["#", "Status", "Runs", "Created"], body);
  /** @param {string} empty what an empty table says */
  function show(sweeps, empty) {
    replaceContent(
      body,
      sweeps.length
        ? sweeps.map((s) =>
            h(
              "tr",
              { dataset: { sweepId: String(s.id) } },
              h("td", {}, h("a", { href: sweepUrl(s.id), text: String(s.id) })),
              h("td", {}, statusBadge(s.status)),
              h("td", {
                class: "number",
                text: `${s.progress?.ok ?? 0} / ${s.progress?.total ?? 0}`,
              }),
              h("td", { class: "nowrap", text: formatTime(s.created_at) }),
            ),
          )
        : h("tr", {}, h("td", { colspan: "4", class: "empty", text: empty })),
    );
  }
  return { element, show };
}

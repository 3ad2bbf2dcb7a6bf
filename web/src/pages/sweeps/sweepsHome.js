// pages/sweeps/ owns sweeps and correlations: the sweep form, the sweeps page (#/sweeps, this
// module), one sweep's page and its correlations drawn over its data. It may import the shared
// folders; never another page.
//
// Sweeps and correlations: start a sweep, the sweeps so far, and every correlation the store
// holds (cached from earlier sweeps), each opening its sweep.

import { listCorrelations, listSweeps } from "../../api/client.js";
import { sweepsTable } from "../../lists/sweepsTable.js";
import { sweepUrl } from "../../routes.js";
import { h, replaceContent } from "../../ui/dom.js";
import { formatFixed } from "../../ui/format.js";
import { composer, scrollingTable } from "../../ui/layout.js";
import { rangeText } from "./correlationCurves.js";
import { createSweepForm } from "./sweepForm.js";

export function createSweepsHome() {
  const form = createSweepForm({ onSubmitted: (id) => (location.hash = sweepUrl(id)) });
  const sweeps = sweepsTable();
  const correlationsBody = h("tbody");
  const element = h(
    "div",
    { class: "home" },
    composer("new sweep", "New sweep", form.element),
    h(
      "section",
      { class: "runs-list" },
      h("h2", { text: "Sweeps" }),
      sweeps.element,
      h("h2", { text: "Cached correlations" }),
      scrollingTable(
        { dataset: { testid: "cached-correlations" } },
        ["Correlation", "R²", "Points", "Holds for", "Sweep"],
        correlationsBody,
      ),
    ),
  );

  async function load() {
    const [sweepPage, correlations] = await Promise.all([
      listSweeps({ limit: 50 }).catch(() => ({ items: [] })),
      listCorrelations().catch(() => ({ items: [] })),
    ]);
    sweeps.show(sweepPage.items, "No sweeps yet.");
    replaceContent(
      correlationsBody,
      correlations.items.length
        ? correlations.items.map((c) =>
            h(
              "tr",
              { dataset: { correlationId: String(c.id) } },
              h("td", { title: c.equation, text: c.name }),
              h("td", { class: "number", text: formatFixed(c.r2, 3) }),
              h("td", { class: "number", text: c.points === null ? "—" : String(c.points) }),
              h("td", { text: rangeText(c) }),
              h("td", {}, h("a", { href: sweepUrl(c.sweep_id), text: `sweep ${c.sweep_id}` })),
            ),
          )
        : h("tr", {}, h("td", { colspan: "5", class: "empty", text: "None fitted yet." })),
    );
  }

  load();
  return { element, stop() {} };
}

// pages/soil/ owns soil reports: the form, the reports page (#/soil, this module) and one
// report's page with its parameters, fits and exports. It may import the shared folders; never
// another page.
//
// Soil reports: start one, and the reports so far, each opening its page.

import { listSoilReports } from "../../api/client.js";
import { soilReportUrl } from "../../routes.js";
import { h, replaceContent } from "../../ui/dom.js";
import { formatTime } from "../../ui/format.js";
import { composer, scrollingTable } from "../../ui/layout.js";
import { statusBadge } from "../../ui/status.js";
import { createSoilForm } from "./soilForm.js";

function campaignText(request) {
  const stresses = (request?.confining_kPa ?? []).join(", ");
  return `${request?.test ?? "biaxial"}, σ3 ${stresses} kPa, ${request?.replicates ?? "?"} packings`;
}

export function createSoilHome() {
  const form = createSoilForm({ onSubmitted: (id) => (location.hash = soilReportUrl(id)) });
  const body = h("tbody");
  const element = h(
    "div",
    { class: "home" },
    composer("new soil report", "New soil report (Hardening Soil parameters)", form.element),
    h(
      "section",
      { class: "runs-list" },
      h("h2", { text: "Soil reports" }),
      scrollingTable(
        { dataset: { testid: "soil-reports" } },
        ["#", "Status", "Campaign", "Runs", "Created"],
        body,
      ),
    ),
  );

  async function load() {
    const page = await listSoilReports({ limit: 50 }).catch(() => ({ items: [] }));
    replaceContent(
      body,
      page.items.length
        ? page.items.map((r) =>
            h(
              "tr",
              { dataset: { soilReportId: String(r.id) } },
              h("td", {}, h("a", { href: soilReportUrl(r.id), text: String(r.id) })),
              h("td", {}, statusBadge(r.status)),
              h("td", {
                text: `${campaignText(r.request)}${r.outcome === "partial" ? " (partial)" : ""}`,
              }),
              h("td", {
                class: "number",
                text: `${r.progress?.runs_done ?? 0} / ${r.progress?.runs_total ?? 0}`,
              }),
              h("td", { class: "nowrap", text: formatTime(r.created_at) }),
            ),
          )
        : h("tr", {}, h("td", { colspan: "5", class: "empty", text: "No soil reports yet." })),
    );
  }

  load();
  return { element, stop() {} };
}

// One sweep: its runs as they finish (polled while it runs), then its correlations drawn over
// the data the sweep measured.

import { getSweep, getSweepMeasurements, isActive } from "../../api/client.js";
import { runUrl } from "../../routes.js";
import { statusBadge } from "../../ui/status.js";
import { h, replaceContent } from "../../ui/dom.js";
import { formatTime } from "../../ui/format.js";
import { createPolledPage } from "../../ui/polledPage.js";
import { correlationView } from "./correlationView.js";

function designText(spec) {
  const design = spec?.design ?? {};
  const list = (values) => (Array.isArray(values) ? values.join(", ") : "—");
  const over =
    design.kind === "lhs"
      ? `Latin hypercube of ${design.runs} points, φ_μ ${list(design.friction_deg)}°, E_p ${list(design.E_MPa)} MPa`
      : `grid φ_μ ${list(design.friction_deg)}° × E_p ${list(design.E_MPa)} MPa`;
  return `${over}; seeds ${list(design.seeds)}; σ_c ${list(spec?.confining_kPa)} kPa (${spec?.test ?? "biaxial"})`;
}

export function createSweepDetail(id) {
  const header = h("div", { class: "run-header" });
  const runsHolder = h("div", { class: "sweep-runs" });
  const correlationsHolder = h("div", {
    class: "correlations",
    dataset: { testid: "correlations" },
  });
  let shownKey = null;
  let views = [];

  function renderRuns(sweep) {
    const p = sweep.progress ?? {};
    replaceContent(
      runsHolder,
      h(
        "div",
        { class: "progress" },
        h("progress", {
          max: String(p.total ?? 0),
          value: String((p.ok ?? 0) + (p.failed ?? 0) + (p.cancelled ?? 0)),
          "aria-label": "runs finished",
        }),
        h("span", {
          class: "progress-text",
          text: `${p.ok ?? 0} ok, ${p.failed ?? 0} failed, ${p.running ?? 0} running, ${p.queued ?? 0} queued of ${p.total ?? 0}`,
        }),
      ),
      h(
        "details",
        { class: "notes" },
        h("summary", { text: `Runs (${sweep.runs?.length ?? 0})` }),
        h(
          "p",
          { class: "links" },
          (sweep.runs ?? []).map((run) =>
            h("a", {
              href: runUrl(run.run_id),
              dataset: { status: run.status },
              title: `φ_μ ${run.parameters.friction_deg}°, E_p ${run.parameters.E_MPa} MPa, σ_c ${run.parameters.confining_kPa} kPa, seed ${run.parameters.seed}: ${run.status}`,
              text: `#${run.run_id}`,
            }),
          ),
        ),
      ),
    );
  }

  async function renderCorrelations(sweep) {
    const key = `${sweep.status}|${sweep.correlations?.length ?? 0}`;
    if (key === shownKey) return;
    shownKey = key;
    views.forEach((view) => view.destroy());
    views = [];
    if (!sweep.correlations?.length) {
      replaceContent(
        correlationsHolder,
        h("p", {
          class: "empty",
          text: isActive(sweep.status)
            ? "Fitted when the runs have ended."
            : "No correlation could be fitted to these runs.",
        }),
      );
      return;
    }
    const measurements = (await getSweepMeasurements(id).catch(() => ({ items: [] }))).items;
    views = sweep.correlations.map((c) => correlationView(c, measurements, sweep.correlations));
    replaceContent(correlationsHolder, views);
  }

  async function showSweep(sweep) {
    replaceContent(
      header,
      h("h2", {}, `Sweep ${sweep.id} `, statusBadge(sweep.status)),
      h("p", { class: "spec-summary", text: designText(sweep.spec) }),
      h(
        "dl",
        { class: "facts" },
        h("dt", { text: "Created" }),
        h("dd", { text: formatTime(sweep.created_at) }),
        h("dt", { text: "Finished" }),
        h("dd", { text: formatTime(sweep.finished_at) }),
      ),
    );
    renderRuns(sweep);
    await renderCorrelations(sweep);
  }

  const page = createPolledPage({
    name: "Sweep",
    id,
    section: { class: "run-page sweep-page", dataset: { sweepId: String(id) } },
    back: { href: "#/sweeps", text: "← Sweeps and correlations" },
    header,
    body: [runsHolder, h("h3", { text: "Correlations" }), correlationsHolder],
    load: getSweep,
    show: showSweep,
    destroy: () => views.forEach((view) => view.destroy()),
  });
  return page;
}

// How a run's status reads: a badge, and a progress bar with the phase while it runs.

import { h } from "./dom.js";

export function statusBadge(status) {
  return h("span", { class: `badge status-${status}`, dataset: { status }, text: status });
}

export function progressBar(run) {
  const percent = Number.isFinite(run.progress_percent) ? run.progress_percent : 0;
  return h(
    "div",
    { class: "progress" },
    h("progress", { max: "100", value: String(percent), "aria-label": "progress" }),
    h("span", {
      class: "progress-text",
      text: `${percent.toFixed(0)} %${run.phase ? ` · ${run.phase}` : ""}`,
    }),
  );
}

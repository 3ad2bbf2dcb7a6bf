// One fitted correlation: its law drawn over its data points (correlationCurves.js), with the
// equation, R², the number of points and the range it holds for.

import { lineChart } from "../../charts/lineChart.js";
import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";
import { correlationPlot, rangeText } from "./correlationCurves.js";

export function correlationFacts(correlation) {
  const parameters = Object.entries(correlation.parameters ?? {})
    .map(([name, value]) => `${name} = ${formatNumber(value, 4)}`)
    .join(", ");
  return h(
    "dl",
    { class: "facts correlation-facts" },
    h("dt", { text: "Law" }),
    h("dd", { text: correlation.equation }),
    h("dt", { text: "Parameters" }),
    h("dd", { text: parameters }),
    h("dt", { text: "R²" }),
    h("dd", { dataset: { value: "r2" }, text: formatFixed(correlation.r2, 4) }),
    h("dt", { text: "Points" }),
    h("dd", { text: correlation.points === null ? "—" : String(correlation.points) }),
    h("dt", { text: "Holds for" }),
    h("dd", { dataset: { value: "range" }, text: rangeText(correlation) || correlation.validity }),
    correlation.validity
      ? [h("dt", { text: "Validity" }), h("dd", { text: correlation.validity })]
      : null,
  );
}

/** @returns {HTMLElement} with .destroy() */
export function correlationView(correlation, measurements, all) {
  const plot = correlationPlot(correlation, measurements, all);
  const chart = plot
    ? lineChart({
        id: `correlation-${correlation.name}`,
        title: correlation.name.replace(/_/g, " "),
        note: "points: the sweep's runs; dashed: the fitted law over the range it holds for",
        ...plot,
      })
    : null;
  const element = h(
    "section",
    {
      class: "correlation",
      dataset: { correlation: correlation.name, correlationId: String(correlation.id) },
    },
    h("h4", { text: correlation.name.replace(/_/g, " ") }),
    correlationFacts(correlation),
    chart,
    correlation.checks?.length > 0
      ? h(
          "details",
          { class: "notes" },
          h("summary", { text: `Checks on data left out (${correlation.checks.length})` }),
          correlation.checks.map((check) => h("p", { text: check.description })),
        )
      : null,
  );
  element.destroy = () => chart?.destroy();
  return element;
}

// Draws the candidate map (candidateMap.js) as SVG: one circle per candidate, larger for more
// packings, the answer ringed; each circle names its values in a tooltip and data attributes.

import { axes, svg } from "../../charts/svg.js";
import { scale } from "../../charts/scales.js";
import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";
import { WORST_ERROR, candidatePlotModel, errorColour } from "./candidateMap.js";

const WIDTH = 560;
const HEIGHT = 340;
const BOX = { left: 62, right: WIDTH - 16, top: 12, bottom: HEIGHT - 44 };

function legend() {
  const steps = [0.5, 1, 2, 3, 5, WORST_ERROR];
  return h(
    "p",
    { class: "chart-note colour-legend" },
    "error of the runs' mean (1 = at tolerance): ",
    steps.map((e) =>
      h("span", { class: "swatch", style: `background:${errorColour(e)}`, text: `≤ ${e}` }),
    ),
    h("span", { class: "swatch", style: `background:${errorColour(null)}`, text: "no value" }),
  );
}

export function candidatePlot(candidates, bounds, answer) {
  const model = candidatePlotModel(candidates, bounds, answer);
  const x = scale(...model.frictionDomain, BOX.left, BOX.right);
  const y = scale(...model.modulusDomain, BOX.bottom, BOX.top, { log: true });
  const circles = model.points.map((p) =>
    svg(
      "circle",
      {
        class: p.answer ? "candidate answer" : "candidate",
        cx: x(p.friction_deg).toFixed(1),
        cy: y(p.E_MPa).toFixed(1),
        r: Math.min(4 + 2 * Math.sqrt(p.runs), 12).toFixed(1),
        fill: p.colour,
        dataset: {
          friction: String(p.friction_deg),
          modulus: String(p.E_MPa),
          error: p.error === null ? "" : String(p.error),
          runs: String(p.runs),
        },
      },
      svg("title", {
        text:
          `φ_μ = ${formatFixed(p.friction_deg, 2)}°, E_p = ${formatNumber(p.E_MPa, 4)} MPa: ` +
          `${p.runs} run${p.runs === 1 ? "" : "s"}, error ${p.error === null ? "—" : formatNumber(p.error)}` +
          (p.answer ? " (the answer)" : ""),
      }),
    ),
  );
  const picture = svg(
    "svg",
    {
      viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
      class: "svg-plot",
      role: "img",
      "aria-label": `${model.points.length} candidates on the friction–modulus plane`,
    },
    axes(x, y, BOX, {
      xLabel: "interparticle friction φ_μ (°)",
      yLabel: "particle modulus E_p (MPa, log)",
    }),
    svg("g", { class: "points" }, circles),
  );
  return h(
    "figure",
    {
      class: "chart",
      dataset: { chart: "candidates", pointCount: String(model.points.length) },
    },
    h("figcaption", { text: "Candidates tried" }),
    model.points.length > 0
      ? picture
      : h("p", { class: "empty", text: "No candidate has finished its runs yet." }),
    legend(),
  );
}

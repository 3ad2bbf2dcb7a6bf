// One target drawn as a strip: the tolerance band around the value asked, the surrogate's
// prediction, each DEM replicate and their mean ± scatter. SVG, so the band and the points can
// be checked by what they are.

import { svg } from "../../charts/svg.js";
import { extent, linearTicks, scale } from "../../charts/scales.js";
import { h } from "../../ui/dom.js";
import { formatNumber } from "../../ui/format.js";

const WIDTH = 520;
const HEIGHT = 64;
const BOX = { left: 10, right: WIDTH - 10, top: 6, bottom: 40 };
const MIDDLE = (BOX.top + BOX.bottom) / 2;

/** The drawing of a target row (answerTargets.js): domain and what sits where. Pure. */
export function bandGeometry(row) {
  const values = [row.lower, row.upper, row.asked, row.predicted, ...row.replicates];
  if (Number.isFinite(row.verified) && Number.isFinite(row.scatter))
    values.push(row.verified - row.scatter, row.verified + row.scatter);
  const [min, max] = extent(values, 0.12);
  const x = scale(min, max, BOX.left, BOX.right);
  return {
    domain: [min, max],
    band: { x: x(row.lower), width: x(row.upper) - x(row.lower) },
    asked: x(row.asked),
    predicted: Number.isFinite(row.predicted) ? x(row.predicted) : null,
    replicates: row.replicates.map((v) => x(v)),
    mean: Number.isFinite(row.verified) ? x(row.verified) : null,
    spread:
      Number.isFinite(row.verified) && Number.isFinite(row.scatter)
        ? [x(row.verified - row.scatter), x(row.verified + row.scatter)]
        : null,
    x,
  };
}

export function toleranceBand(row) {
  const g = bandGeometry(row);
  const ticks = linearTicks(...g.domain, 5);
  const picture = svg(
    "svg",
    {
      viewBox: `0 0 ${WIDTH} ${HEIGHT}`,
      class: "svg-plot band-plot",
      role: "img",
      "aria-label": `${row.label}: tolerance band ${formatNumber(row.lower)} to ${formatNumber(row.upper)} ${row.unit}`,
    },
    svg("rect", {
      class: "tolerance-band",
      x: g.band.x.toFixed(1),
      y: BOX.top,
      width: Math.max(g.band.width, 1).toFixed(1),
      height: BOX.bottom - BOX.top,
      dataset: { lower: String(row.lower), upper: String(row.upper) },
    }),
    svg("line", { class: "asked", x1: g.asked, x2: g.asked, y1: BOX.top, y2: BOX.bottom }),
    ticks.map((v) =>
      svg("text", {
        class: "tick-label",
        x: g.x(v),
        y: HEIGHT - 6,
        "text-anchor": "middle",
        text: formatNumber(v),
      }),
    ),
    g.spread
      ? svg("line", { class: "spread", x1: g.spread[0], x2: g.spread[1], y1: MIDDLE, y2: MIDDLE })
      : null,
    g.replicates.map((cx, k) =>
      svg("circle", {
        class: "replicate",
        cx: cx.toFixed(1),
        cy: MIDDLE,
        r: 4,
        dataset: { value: String(row.replicates[k]) },
      }),
    ),
    g.mean !== null
      ? svg("rect", {
          class: "mean",
          x: (g.mean - 1.5).toFixed(1),
          y: BOX.top + 3,
          width: 3,
          height: BOX.bottom - BOX.top - 6,
          dataset: { value: String(row.verified) },
        })
      : null,
    g.predicted !== null
      ? svg("path", {
          class: "predicted",
          d: `M${g.predicted.toFixed(1)},${BOX.top + 2} l-5,-6 h10 z`,
          dataset: { value: String(row.predicted) },
        })
      : null,
  );
  return h(
    "figure",
    { class: "band", dataset: { target: row.name, replicateCount: String(row.replicates.length) } },
    h("figcaption", {}, row.label, h("span", { class: "unit", text: ` (${row.unit})` })),
    picture,
  );
}

export function bandLegend() {
  return h(
    "p",
    { class: "chart-note" },
    "shaded: asked ± tolerance (line: asked); ▼ predicted by the surrogate; dots: each DEM ",
    "replicate; bar: their mean, line: ± one standard deviation",
  );
}

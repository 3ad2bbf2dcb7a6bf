// charts/ owns drawing: uPlot line plots (this module, the only one that knows uPlot) and the
// small SVG plots (svg.js, scales.js) for what uPlot is not made for. It may import ui/; it
// knows no result, request or page: callers give it series.
//
// Line plots with uPlot (small, fast, canvas). A plot is described by its axes and a list of
// series {label, role, stage, x, y}; the role says how it is drawn and the stage picks the
// colour, so a confining stress keeps its colour across the q–ε1, εv–ε1 and Mohr plots.

import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { alignSeries } from "../results/alignSeries.js";
import { h } from "../ui/dom.js";

const PALETTE = [
  "#1f77b4",
  "#d62728",
  "#2ca02c",
  "#9467bd",
  "#ff7f0e",
  "#17becf",
  "#8c564b",
  "#e377c2",
];
const MARKER_COLOUR = "#c0392b";
const HEIGHT_PX = 320;

export const colourOf = (stage) => PALETTE[(stage ?? 0) % PALETTE.length];

// Points with no line between them.
const pointsOnly = (colour, size) => ({
  stroke: colour,
  fill: colour,
  paths: () => null,
  points: { show: true, size, stroke: colour, fill: colour },
});

function seriesStyle(series) {
  const colour = colourOf(series.stage);
  switch (series.role) {
    case "model":
      return { stroke: colour, width: 2, dash: [7, 4], points: { show: false }, spanGaps: true };
    case "marker":
      return pointsOnly(MARKER_COLOUR, 9);
    case "points":
      return pointsOnly(colour, 7);
    case "circle":
      return { stroke: colour, width: 1.5, points: { show: false }, spanGaps: true };
    case "envelope":
      return series.envelope === "residual"
        ? { stroke: "#777", width: 1.5, dash: [4, 4], points: { show: false }, spanGaps: true }
        : { stroke: "#222", width: 2, points: { show: false }, spanGaps: true };
    default:
      return { stroke: colour, width: 1.5, spanGaps: true };
  }
}

// From zero up to as many kPa as the x axis spans over the same number of pixels (or more,
// should the data need it).
function equalAspectRange(chart, dataMin, dataMax) {
  const { min, max } = chart.scales.x;
  const { width, height } = chart.bbox;
  const span = width > 0 && Number.isFinite(max - min) ? ((max - min) * height) / width : 0;
  return [0, Math.max(span, dataMax * 1.05)];
}

/**
 * Draws a plot into a new element and returns it (with .destroy()).
 * @param {{id: string, title: string, xLabel: string, yLabel: string, xLog?: boolean,
 *          yLog?: boolean, yDown?: boolean, equalAspect?: boolean, series: object[],
 *          note?: string}} plot
 *          yDown: values grow downwards, as compression curves are drawn; equalAspect: a kPa is
 *          as long on both axes, so that Mohr circles are round
 * The figure says how many points it draws (data-point-count) and keeps the uPlot instance as
 * figure.uplot, so a test can tell a plot with data from one with only axes.
 */
export function lineChart(plot) {
  const canvasHolder = h("div", { class: "chart-canvas" });
  const figure = h(
    "figure",
    { class: "chart", dataset: { chart: plot.id, seriesCount: String(plot.series.length) } },
    h("figcaption", { text: plot.title }),
    canvasHolder,
    plot.note ? h("p", { class: "chart-note", text: plot.note }) : null,
  );
  if (plot.series.length === 0) {
    canvasHolder.append(h("p", { class: "empty", text: "Nothing to plot yet." }));
    figure.dataset.pointCount = "0";
    figure.destroy = () => {};
    return figure;
  }
  const { x, ys } = alignSeries(plot.series);
  figure.dataset.pointCount = String(
    ys.reduce((sum, column) => sum + column.filter((v) => v !== null).length, 0),
  );
  const options = {
    width: 600,
    height: HEIGHT_PX,
    scales: {
      x: plot.xLog ? { time: false, distr: 3, log: 10 } : { time: false },
      y: plot.yDown
        ? { dir: -1 }
        : plot.equalAspect
          ? { range: equalAspectRange }
          : plot.yLog
            ? { distr: 3, log: 10 }
            : {},
    },
    axes: [{ label: plot.xLabel }, { label: plot.yLabel, size: 60 }],
    series: [
      { label: plot.xLabel },
      ...plot.series.map((one) => ({ label: one.label, ...seriesStyle(one) })),
    ],
    legend: { live: false },
    cursor: { drag: { x: true, y: true, uni: 50 } },
  };
  const chart = new uPlot(options, [x, ...ys], canvasHolder);
  figure.uplot = chart;
  // uPlot draws at a fixed size: follow the width the layout gives the plot.
  const resize = new ResizeObserver(() => {
    const width = Math.floor(canvasHolder.clientWidth);
    if (width > 0 && width !== chart.width) chart.setSize({ width, height: HEIGHT_PX });
  });
  resize.observe(canvasHolder);
  figure.destroy = () => {
    resize.disconnect();
    chart.destroy();
  };
  return figure;
}

// A few SVG helpers for the plots uPlot is not made for (points coloured by a value, bands):
// elements in the SVG namespace, and a frame with ticks and axis labels.

import { formatCompact } from "../ui/format.js";
import { linearTicks, logTicks } from "./scales.js";

const NS = "http://www.w3.org/2000/svg";

export function svg(tag, attributes = {}, ...children) {
  const element = document.createElementNS(NS, tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (value === null || value === undefined || value === false) continue;
    if (key === "text") element.textContent = value;
    else if (key === "dataset")
      for (const [name, v] of Object.entries(value)) element.dataset[name] = v;
    else element.setAttribute(key, String(value));
  }
  for (const child of children.flat()) if (child) element.append(child);
  return element;
}

/** Ticks, grid lines and labels for an x and a y scale inside `box` {left, right, top, bottom}. */
export function axes(x, y, box, { xLabel, yLabel }) {
  const xTicks = x.log ? logTicks(x.min, x.max) : linearTicks(x.min, x.max);
  const yTicks = y.log ? logTicks(y.min, y.max) : linearTicks(y.min, y.max);
  return svg(
    "g",
    { class: "axes" },
    svg("rect", {
      class: "frame",
      x: box.left,
      y: box.top,
      width: box.right - box.left,
      height: box.bottom - box.top,
    }),
    xTicks.map((v) =>
      svg(
        "g",
        { class: "tick" },
        svg("line", { x1: x(v), x2: x(v), y1: box.top, y2: box.bottom }),
        svg("text", {
          x: x(v),
          y: box.bottom + 14,
          "text-anchor": "middle",
          text: formatCompact(v),
        }),
      ),
    ),
    yTicks.map((v) =>
      svg(
        "g",
        { class: "tick" },
        svg("line", { x1: box.left, x2: box.right, y1: y(v), y2: y(v) }),
        svg("text", { x: box.left - 5, y: y(v) + 4, "text-anchor": "end", text: formatCompact(v) }),
      ),
    ),
    xLabel
      ? svg("text", {
          class: "axis-label",
          x: (box.left + box.right) / 2,
          y: box.bottom + 30,
          "text-anchor": "middle",
          text: xLabel,
        })
      : null,
    yLabel
      ? svg("text", {
          class: "axis-label",
          x: -(box.top + box.bottom) / 2,
          y: 12,
          transform: "rotate(-90)",
          "text-anchor": "middle",
          text: yLabel,
        })
      : null,
  );
}

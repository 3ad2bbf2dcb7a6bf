// The sample the test ran on, as the packing reported it.

import { h } from "../../ui/dom.js";
import { formatFixed, formatNumber } from "../../ui/format.js";

export function packingSummary(packing) {
  if (!packing) return null;
  const box = Array.isArray(packing.box_mm)
    ? packing.box_mm.map((size) => formatFixed(size, 1)).join(" × ")
    : null;
  const facts = [
    ["Particles", Number.isFinite(packing.particles) ? String(packing.particles) : "—"],
    ["Porosity n", formatFixed(packing.porosity, 4)],
    Number.isFinite(packing.relative_density)
      ? ["Relative density D_r", formatFixed(packing.relative_density, 2)]
      : null,
    Number.isFinite(packing.densest_porosity) && Number.isFinite(packing.loosest_porosity)
      ? [
          "This seed's range n",
          `${formatFixed(packing.densest_porosity, 4)} – ${formatFixed(packing.loosest_porosity, 4)}`,
        ]
      : null,
    ["Coordination number Z", formatFixed(packing.coordination_number, 2)],
    box ? ["Box (mm)", box] : null,
    ["Mean diameter (mm)", formatFixed(packing.mean_diameter_mm, 3)],
    ["Packing stress (kPa)", formatNumber(packing.stress_kPa, 3)],
    packing.source ? ["Source", packing.source] : null,
  ].filter(Boolean);
  return h(
    "section",
    { class: "packing" },
    h("h3", { text: "Sample" }),
    h(
      "dl",
      { class: "facts" },
      facts.map(([term, value]) => [h("dt", { text: term }), h("dd", { text: value })]),
    ),
  );
}

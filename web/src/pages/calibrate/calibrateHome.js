// pages/calibrate/ owns calibrating: the calibration form (its fields' presentation, its
// request), the calibrate page (#/, this module) and one calibration's page (#/calibrations/<id>)
// with its answer, tolerance bands, candidates and material. It may import the shared folders
// (api, contract, forms, charts, lists, results, ui); never another page.
//
// The first page: what the laboratory measured in, particle parameters out. The form, and
// beside it the latest calibrations.

import { listCalibrations } from "../../api/client.js";
import { calibrationUrl } from "../../routes.js";
import { statusBadge } from "../../ui/status.js";
import { h, replaceContent } from "../../ui/dom.js";
import { formatTime } from "../../ui/format.js";
import { composer } from "../../ui/layout.js";
import { summariseTargets } from "../../lists/targetSummary.js";

export function createCalibrateHome(calibrationForm) {
  const recent = h("ul", { class: "recent", dataset: { testid: "recent-calibrations" } });
  const element = h(
    "div",
    { class: "home" },
    composer(
      "new calibration",
      "Calibrate a DEM material",
      h("p", {
        class: "intro",
        text:
          "Give what the soil laboratory measured; graincal finds the particle parameters whose " +
          "virtual tests reproduce it, verifies them with DEM on replicate packings and says how " +
          "close they came.",
      }),
      calibrationForm.element,
    ),
    h(
      "section",
      { class: "runs-list" },
      h("h2", { text: "Latest calibrations" }),
      recent,
      h("p", {}, h("a", { href: "#/history", text: "All calibrations, sweeps and runs →" })),
    ),
  );

  async function load() {
    let page;
    try {
      page = await listCalibrations({ limit: 8 });
    } catch (error) {
      replaceContent(recent, h("li", { class: "failure", text: error.message }));
      return;
    }
    replaceContent(
      recent,
      page.items.length
        ? page.items.map((c) =>
            h(
              "li",
              { dataset: { calibrationId: String(c.id) } },
              h("a", { href: calibrationUrl(c.id), text: `Calibration ${c.id}` }),
              " ",
              statusBadge(c.status),
              c.outcome ? ` ${c.outcome} ` : " ",
              h("div", {
                class: "spec-summary",
                text: `${summariseTargets(c.request)} · ${formatTime(c.created_at)}`,
              }),
            ),
          )
        : h("li", { class: "empty", text: "None yet." }),
    );
  }

  return { element, start: load, stop() {} };
}

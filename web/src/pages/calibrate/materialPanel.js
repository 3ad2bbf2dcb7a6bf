// The calibrated material for the user's own DEM code, as the server writes it
// (GET /api/calibrations/<id>/material): a graincal spec, Yade lines or a LIGGGHTS block, with
// the contact-law profile it was calibrated under, the warnings where it does not carry over,
// and buttons to copy or save it.

import { getMaterial } from "../../api/client.js";
import { h, replaceContent } from "../../ui/dom.js";
import { downloadText } from "../../ui/download.js";

const FORMATS = [
  ["graincal", "graincal spec"],
  ["yade", "Yade"],
  ["liggghts", "LIGGGHTS"],
];

async function copyText(text) {
  if (navigator.clipboard?.writeText) {
    await navigator.clipboard.writeText(text);
    return;
  }
  const area = Object.assign(document.createElement("textarea"), { value: text });
  document.body.append(area);
  area.select();
  document.execCommand("copy");
  area.remove();
}

export function materialPanel(calibrationId) {
  const body = h("div", { class: "material-body", "aria-live": "polite" });
  const tabs = FORMATS.map(([format, label]) =>
    h("button", {
      type: "button",
      role: "tab",
      class: "tab",
      dataset: { format },
      "aria-selected": "false",
      text: label,
      onClick: () => show(format),
    }),
  );
  const element = h(
    "section",
    { class: "material", dataset: { testid: "material" } },
    h("h3", { text: "The material, for your DEM code" }),
    h("div", { class: "tabs", role: "tablist", "aria-label": "DEM code" }, tabs),
    body,
  );

  async function show(format) {
    for (const tab of tabs)
      tab.setAttribute("aria-selected", String(tab.dataset.format === format));
    replaceContent(body, h("p", { class: "empty", text: "Loading…" }));
    let material;
    try {
      material = await getMaterial(calibrationId, format);
    } catch (error) {
      replaceContent(body, h("p", { class: "failure", role: "alert", text: error.message }));
      return;
    }
    const status = h("span", { class: "copy-status", role: "status" });
    replaceContent(
      body,
      h(
        "p",
        { class: "note" },
        `Calibrated under the "${material.profile}" contact-law profile; `,
        `this format is for the "${material.native_profile}" profile.`,
      ),
      material.warnings.length > 0
        ? h(
            "ul",
            { class: "warnings", dataset: { testid: "material-warnings" } },
            material.warnings.map((w) => h("li", { text: w })),
          )
        : null,
      h("pre", {
        class: "material-text",
        tabindex: "0",
        dataset: { format: material.format, testid: "material-text" },
        text: material.text,
      }),
      h(
        "div",
        { class: "run-actions" },
        h("button", {
          type: "button",
          text: "Copy",
          onClick: async () => {
            try {
              await copyText(material.text);
              status.textContent = "copied";
            } catch (error) {
              status.textContent = `cannot copy: ${error.message}`;
            }
          },
        }),
        h("button", {
          type: "button",
          text: `Save as ${material.filename}`,
          onClick: () => downloadText(material.filename, material.text, material.media_type),
        }),
        status,
      ),
    );
  }

  show("graincal");
  return element;
}

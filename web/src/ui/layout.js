// The page's recurring frames: the composer section of a home page (a form under its title) and
// a table that scrolls sideways on a narrow screen.

import { h } from "./dom.js";

/** A home page's form, titled; label names the section for assistive technology. */
export const composer = (label, title, ...content) =>
  h("section", { class: "composer", "aria-label": label }, h("h2", { text: title }), content);

/**
 * @param {object} attributes the table's (class defaults to "runs-table")
 * @param {(string|Node)[]} headers a string is a header cell's text
 * @param {HTMLElement|HTMLElement[]} body a tbody, or the rows
 */
export function scrollingTable(attributes, headers, body) {
  return h(
    "div",
    { class: "table-scroll" },
    h(
      "table",
      { class: "runs-table", ...attributes },
      h(
        "thead",
        {},
        h(
          "tr",
          {},
          headers.map((cell) => (typeof cell === "string" ? h("th", { text: cell }) : cell)),
        ),
      ),
      Array.isArray(body) ? h("tbody", {}, body) : body,
    ),
  );
}

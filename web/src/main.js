// The page: a composer with the runs list (#/), or one run (#/runs/<id>). The form lives for
// the whole visit, so going back to it after opening a run keeps what was typed.

import "./styles.css";
import { getHealth } from "./api/client.js";
import { createRunForm } from "./form/runForm.js";
import { createRunPage } from "./run/runPage.js";
import { createRunsList } from "./runs/runsList.js";
import { formValuesFromSpec } from "./spec/specBuilder.js";
import { h } from "./ui/dom.js";

const view = document.getElementById("view");
const healthLine = document.getElementById("health");

const runForm = createRunForm({
  onSubmitted: (id) => {
    location.hash = `#/runs/${id}`;
  },
});
const runsList = createRunsList();
const home = h(
  "div",
  { class: "home" },
  h(
    "section",
    { class: "composer", "aria-label": "new run" },
    h("h2", { text: "New run" }),
    runForm.element,
  ),
  runsList.element,
);

let currentPage = null;

function route() {
  currentPage?.stop();
  currentPage = null;
  const match = /^#\/runs\/(\d+)$/.exec(location.hash);
  if (match) {
    runsList.stop();
    currentPage = createRunPage(Number(match[1]), {
      onEditSpec: (spec) => {
        runForm.load(formValuesFromSpec(spec));
        location.hash = "#/";
      },
    });
    view.replaceChildren(currentPage.element);
  } else {
    view.replaceChildren(home);
    runsList.start();
  }
  window.scrollTo(0, 0);
}

async function showHealth() {
  try {
    const health = await getHealth();
    healthLine.textContent =
      `engine ${health.engine_version} · ${health.running} running · ` +
      `${health.queue_length} queued · ${health.workers} workers · database ${health.database}`;
    healthLine.dataset.status = health.status;
  } catch (error) {
    healthLine.textContent = `server unreachable: ${error.message}`;
    healthLine.dataset.status = "down";
  }
}

window.addEventListener("hashchange", route);
route();
showHealth();
setInterval(showHealth, 10000);

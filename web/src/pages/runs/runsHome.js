// pages/runs/ owns single runs: the run form (its fields' presentation, its spec), the runs page
// (#/runs, this module) and one run's page with its shear or oedometer report. It may import
// the shared folders; never another page.
//
// Single runs: compose one (the run form, kept for the whole visit) beside the runs so far.

import { createRunsList } from "../../lists/runsList.js";
import { h } from "../../ui/dom.js";
import { composer } from "../../ui/layout.js";

export function createRunsHome(runForm) {
  const runsList = createRunsList();
  const element = h(
    "div",
    { class: "home" },
    composer("new run", "New run", runForm.element),
    runsList.element,
  );
  return { element, start: () => runsList.start(), stop: () => runsList.stop() };
}

// The page: calibrate (#/), one calibration, sweeps and correlations, soil reports, single runs,
// history (routes.js). The forms live for the whole visit, so going back to one keeps what was
// typed.

import "./styles.css";
import { getHealth } from "./api/client.js";
import { describeHealth } from "./ui/health.js";
import { createCalibrateHome } from "./pages/calibrate/calibrateHome.js";
import { createCalibrationForm } from "./pages/calibrate/calibrationForm.js";
import { createCalibrationDetail } from "./pages/calibrate/calibrationDetail.js";
import { calibrationValuesFromRequest } from "./pages/calibrate/calibrationRequest.js";
import { createRunForm } from "./pages/runs/runForm.js";
import { createHistoryPage } from "./pages/history/historyPage.js";
import { calibrationUrl, parseRoute, runUrl, sectionOf } from "./routes.js";
import { createRunDetail } from "./pages/runs/runDetail.js";
import { createRunsHome } from "./pages/runs/runsHome.js";
import { formValuesFromSpec } from "./pages/runs/runSpec.js";
import { createSoilReportDetail } from "./pages/soil/soilDetail.js";
import { createSoilHome } from "./pages/soil/soilHome.js";
import { createSweepDetail } from "./pages/sweeps/sweepDetail.js";
import { createSweepsHome } from "./pages/sweeps/sweepsHome.js";

const view = document.getElementById("view");
const healthLine = document.getElementById("health");

const calibrationForm = createCalibrationForm({
  onSubmitted: (id) => {
    location.hash = calibrationUrl(id);
  },
});
const calibratePage = createCalibrateHome(calibrationForm);
const runForm = createRunForm({
  onSubmitted: (id) => {
    location.hash = runUrl(id);
  },
});
const runsHome = createRunsHome(runForm);

let current = null;

// A detail page's edit puts what it shows back in the form that sends it, on the form's page.
const editIn = (form, valuesOf, formHash) => (sent) => {
  form.load(valuesOf(sent));
  location.hash = formHash;
};

function pageFor(route) {
  switch (route.page) {
    case "calibration":
      return createCalibrationDetail(route.id, {
        onEditRequest: editIn(calibrationForm, calibrationValuesFromRequest, "#/"),
      });
    case "sweeps":
      return createSweepsHome();
    case "sweep":
      return createSweepDetail(route.id);
    case "soil":
      return createSoilHome();
    case "soil-report":
      return createSoilReportDetail(route.id);
    case "runs":
      runsHome.start();
      return runsHome;
    case "run":
      return createRunDetail(route.id, {
        onEditSpec: editIn(runForm, formValuesFromSpec, "#/runs"),
      });
    case "history":
      return createHistoryPage();
    default:
      calibratePage.start();
      return calibratePage;
  }
}

function route() {
  current?.stop();
  const where = parseRoute(location.hash);
  current = pageFor(where);
  view.replaceChildren(current.element);
  const section = sectionOf(where.page);
  for (const link of document.querySelectorAll("nav.sections a"))
    link.toggleAttribute("aria-current", link.dataset.section === section);
  window.scrollTo(0, 0);
}

async function showHealth() {
  try {
    const line = describeHealth(await getHealth());
    healthLine.textContent = line.text;
    healthLine.dataset.status = line.status;
  } catch (error) {
    healthLine.textContent = `server unreachable: ${error.message}`;
    healthLine.dataset.status = "down";
  }
}

window.addEventListener("hashchange", route);
route();
showHealth();
setInterval(showHealth, 10000);

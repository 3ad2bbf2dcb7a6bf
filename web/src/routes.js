// The page's addresses (hash routing, so any page can be bookmarked or reopened by URL):
//   #/                      calibrate: targets in, particle parameters out
//   #/calibrations/<id>     one calibration: its progress, then its answer and material
//   #/sweeps                start a sweep; the sweeps and the cached correlations
//   #/sweeps/<id>           one sweep: its runs and its correlations over their data
//   #/soil                  start a soil report (Hardening Soil parameters); the reports
//   #/soil/<id>             one soil report: its runs, then its parameters, fits and exports
//   #/runs                  compose a single laboratory run; the runs
//   #/runs/<id>             one run
//   #/history               calibrations, sweeps and runs from the store, filterable

const PATTERNS = [
  [/^#?\/?$/, "calibrate"],
  [/^#\/calibrations\/(\d+)$/, "calibration"],
  [/^#\/sweeps$/, "sweeps"],
  [/^#\/sweeps\/(\d+)$/, "sweep"],
  [/^#\/soil$/, "soil"],
  [/^#\/soil\/(\d+)$/, "soil-report"],
  [/^#\/runs$/, "runs"],
  [/^#\/runs\/(\d+)$/, "run"],
  [/^#\/history$/, "history"],
];

/** @returns {{page: string, id?: number}} an unknown address is the calibrate page */
export function parseRoute(hash) {
  for (const [pattern, page] of PATTERNS) {
    const match = pattern.exec(hash ?? "");
    if (match) return match[1] ? { page, id: Number(match[1]) } : { page };
  }
  return { page: "calibrate" };
}

export const calibrationUrl = (id) => `#/calibrations/${id}`;
export const sweepUrl = (id) => `#/sweeps/${id}`;
export const runUrl = (id) => `#/runs/${id}`;
export const soilReportUrl = (id) => `#/soil/${id}`;

/** The navigation entry a page belongs to. */
export function sectionOf(page) {
  if (page === "calibrate" || page === "calibration") return "calibrate";
  if (page === "sweeps" || page === "sweep") return "sweeps";
  if (page === "soil" || page === "soil-report") return "soil";
  if (page === "runs" || page === "run") return "runs";
  return page;
}

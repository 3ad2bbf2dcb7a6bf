// A calibration's answer as CSV for a spreadsheet: three tables one after the other, separated
// by an empty line: the parameters (with their intervals when the answer gives them), the
// targets (asked, band, predicted, verified mean ± scatter over the replicates, verdict), and
// the verifying replicates.

import { toCsv } from "../../results/curvesCsv.js";
import { parameterRows, targetRows } from "./answerTargets.js";

export function answerCsv(answer, request) {
  const parameters = toCsv(
    ["parameter", "value", "interval_lower", "interval_upper", "unit"],
    parameterRows(answer, request).map((p) => [
      p.name,
      p.value,
      p.interval?.[0],
      p.interval?.[1],
      p.unit,
    ]),
  );
  const targets = toCsv(
    [
      "target",
      "asked",
      "tolerance_lower",
      "tolerance_upper",
      "predicted",
      "verified_mean",
      "scatter",
      "replicates",
      "within_tolerance",
      "unit",
    ],
    targetRows(answer, request).map((t) => [
      t.name,
      t.asked,
      t.lower,
      t.upper,
      t.predicted,
      t.verified,
      t.scatter,
      t.count,
      t.within === null ? "" : String(t.within),
      t.unit,
    ]),
  );
  const replicates = toCsv(
    [
      "seed",
      "confining_kPa",
      "ok",
      "friction_deg",
      "residual_friction_deg",
      "E50_MPa",
      "E_initial_MPa",
      "poisson",
      "from_cache",
      "reason",
    ],
    (answer?.verification ?? []).map((v) => [
      v.seed,
      v.confining_kPa,
      String(v.ok !== false),
      v.friction_deg,
      v.residual_friction_deg,
      v.E50_MPa,
      v.E_initial_MPa,
      v.poisson,
      v.from_cache === undefined ? "" : String(v.from_cache),
      v.reason ?? "",
    ]),
  );
  return [parameters, targets, replicates].join("\n");
}

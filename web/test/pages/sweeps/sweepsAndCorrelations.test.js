import { describe, expect, it } from "vitest";
import { verificationSeries } from "../../../src/pages/calibrate/verificationSeries.js";
import { filterCalibrations } from "../../../src/pages/history/historyPage.js";
import { linearTicks, logTicks, scale } from "../../../src/charts/scales.js";
import {
  ATMOSPHERIC_KPA,
  correlationPlot,
  frictionNamed,
  rangeText,
} from "../../../src/pages/sweeps/correlationCurves.js";
import {
  buildSweepRequest,
  defaultSweepValues,
  withSweepEdit,
} from "../../../src/pages/sweeps/sweepFields.js";

import { biaxialResult } from "../../fixtures.js";
import { generatedSchemas as schemas } from "../../generatedContract.js";
import { withFieldTexts as edited } from "../../../src/forms/requestBuilder.js";

// The study's peak friction law (SPEC §3) as a fitted correlation, and four sweep points on it.
const study = (phi) => 4.97 + (47.27 * phi) / (29.07 + phi);
const peak = {
  id: 1,
  sweep_id: 2,
  name: "peak_friction",
  equation: "φ_peak = a + b·φ_μ/(c + φ_μ)",
  parameters: { a: 4.97, b: 47.27, c: 29.07 },
  r2: 0.99,
  points: 4,
  ranges: [{ name: "friction_deg", unit: "deg", min: 10, max: 45 }],
  validity: "at E_p = 800 MPa",
};
const measurements = [10, 20, 30, 45].map((phi, k) => ({
  run_id: k + 1,
  ok: true,
  friction_deg: phi,
  E_MPa: 800,
  confining_kPa: 100,
  peak_friction_deg: study(phi) + (k % 2 ? 0.3 : -0.3),
  E_initial_MPa: 10 + k,
  E50_MPa: 5 + k,
  poisson_ratio: 0.3,
}));

describe("a correlation over its data", () => {
  it("draws the law over the range it holds for and the runs as points", () => {
    const plot = correlationPlot(peak, [...measurements, { ok: false, friction_deg: 60 }]);
    const [points, law] = plot.series;
    expect(points.role).toBe("points");
    expect(points.x).toEqual([10, 20, 30, 45]);
    expect(law.role).toBe("model");
    expect(law.x[0]).toBe(10);
    expect(law.x[law.x.length - 1]).toBe(45);
    // The curve is the study's law (≈ 29° at φ_μ = 30°, SPEC §3).
    law.x.forEach((x, k) => expect(law.y[k]).toBeCloseTo(study(x), 9));
    expect(study(30)).toBeCloseTo(28.98, 2);
  });

  it("draws Janbu's law in MPa against σ_c for its own parameter set", () => {
    const janbu = {
      name: "janbu_initial_modulus",
      equation:
        "E_i/p_a = K·(σ_c/p_a)^n, p_a = 101.325 kPa (φ_μ = 30°, E_p = 800 MPa, ν_p = 0.25, μ_r = 0)",
      parameters: { K: 180, n: 0.45 },
      ranges: [{ name: "confining_kPa", unit: "kPa", min: 50, max: 200 }],
    };
    const plot = correlationPlot(janbu, measurements);
    expect(plot.xLog && plot.yLog).toBe(true);
    expect(plot.series[0].x).toEqual([100]);
    const law = plot.series[1];
    // At σ_c = p_a, E_i = K p_a.
    const e = law.y[law.x.findIndex((s) => Math.abs(s - 50) < 1e-9)];
    expect(e).toBeCloseTo((ATMOSPHERIC_KPA * 180 * (50 / ATMOSPHERIC_KPA) ** 0.45) / 1000, 9);
    expect(frictionNamed(janbu.equation)).toBe(30);
  });

  it("draws the stiffness scaling per φ_μ on log axes", () => {
    const scaling = {
      name: "stiffness_scaling_secant50",
      parameters: { m: 0.4, "A(φ_μ = 30°, ν_p = 0.25, μ_r = 0)": 2.5 },
    };
    const plot = correlationPlot(scaling, measurements);
    expect(plot.series.map((s) => s.label)).toEqual(["φ_μ = 30°", "fit, φ_μ = 30°"]);
    expect(plot.series[0].y[0]).toBeCloseTo(7 / 800, 12);
  });

  it("names the range and leaves unknown correlations undrawn", () => {
    expect(rangeText(peak)).toBe("φ_μ 10–45°");
    expect(correlationPlot({ name: "something_new", parameters: {} }, [])).toBeNull();
  });
});

describe("the sweep request", () => {
  it("sends a grid by default and counts its runs", () => {
    const { request, errors, runs } = buildSweepRequest(defaultSweepValues(schemas), schemas);
    expect(errors).toEqual([]);
    expect(request.design).toEqual({
      kind: "grid",
      friction_deg: [10, 20, 30, 45],
      E_MPa: [800],
      seeds: [1],
    });
    expect(request.confining_kPa).toEqual([50, 100, 200]);
    expect(runs).toBe(12);
  });

  it("sends a Latin hypercube with its bounds, points and seed", () => {
    const values = edited(defaultSweepValues(schemas), {
      "/design/kind": "lhs",
      "lhs:/design/runs": "5",
    });
    const { request, runs } = buildSweepRequest(values, schemas);
    expect(request.design).toEqual({
      kind: "lhs",
      friction_deg: [5, 60],
      E_MPa: [200, 20000],
      runs: 5,
      seed: 7,
      seeds: [1],
    });
    expect(runs).toBe(15);
  });

  it("refuses a bound that is not a pair", () => {
    const values = edited(defaultSweepValues(schemas), {
      "/design/kind": "lhs",
      "lhs:/design/E_MPa": "200, 300, 400",
    });
    expect(buildSweepRequest(values, schemas).errors).toEqual([
      { pointer: "/design/E_MPa", message: "needs two values: lower, upper (or one to fix it)" },
    ]);
  });

  it("keeps what was typed for the grid while the hypercube is shown, and sends only the design shown", () => {
    const grid = edited(defaultSweepValues(schemas), { "grid:/design/friction_deg": "12, 24" });
    const lhs = withSweepEdit(grid, "/design/kind", "lhs", schemas);
    expect(buildSweepRequest(lhs, schemas).request.design).toHaveProperty("seed", 7);
    expect(buildSweepRequest(lhs, schemas).request.design.friction_deg).toEqual([5, 60]);
    const back = withSweepEdit(lhs, "/design/kind", "grid", schemas);
    const { request } = buildSweepRequest(back, schemas);
    expect(request.design.friction_deg).toEqual([12, 24]);
    expect(request.design).not.toHaveProperty("runs");
  });

  it("starts from what the served contract says a form starts from", () => {
    // The document compiled into the page: a sweep's examples (a small, quick sample and a
    // design worth sweeping) where it has them, else the server's defaults.
    const { request } = buildSweepRequest(defaultSweepValues());
    expect(request.design).toEqual({
      kind: "grid",
      friction_deg: [10, 20, 30, 45],
      E_MPa: [800],
      seeds: [1],
    });
    expect(request.sample).toEqual({
      width_mm: 20,
      height_mm: 40,
      porosity: null,
      relative_density: 0.9,
    });
    expect(request.confining_kPa).toEqual([50, 100, 200]);
  });
});

describe("the verifying runs' curves", () => {
  it("keeps each replicate apart, with its fit, and the target's envelope", () => {
    const runs = [
      { id: 4, result: biaxialResult },
      {
        id: 5,
        result: {
          ...biaxialResult,
          spec: { ...biaxialResult.spec, sample: { ...biaxialResult.spec.sample, seed: 2 } },
        },
      },
    ];
    const { deviator, mohr } = verificationSeries(runs, 30);
    expect(new Set(deviator.map((s) => s.stage))).toEqual(new Set([0, 1]));
    expect(deviator.filter((s) => s.role === "data").map((s) => s.label)).toContain(
      "seed 2 (run 5)",
    );
    expect(mohr.filter((s) => s.role === "circle")).toHaveLength(2);
    const envelope = mohr.find((s) => s.role === "envelope");
    expect(envelope.y[1] / envelope.x[1]).toBeCloseTo(Math.tan((30 * Math.PI) / 180), 12);
  });
});

describe("the history filter", () => {
  const items = [
    { id: 1, outcome: "converged", request: { targets: { friction_deg: 30 } } },
    { id: 2, outcome: "infeasible", request: { targets: { E_MPa: 20 } } },
  ];
  it("filters by outcome and by words of the targets", () => {
    expect(filterCalibrations(items, { outcome: "infeasible" }).map((c) => c.id)).toEqual([2]);
    expect(filterCalibrations(items, { words: "e50" }).map((c) => c.id)).toEqual([2]);
    expect(filterCalibrations(items, { words: "φ_peak 30" }).map((c) => c.id)).toEqual([1]);
    expect(filterCalibrations(items, { words: "2" }).map((c) => c.id)).toEqual([2]);
  });
});

describe("plot scales", () => {
  it("maps logarithmically and ticks at round values", () => {
    const y = scale(10, 1000, 100, 0, { log: true });
    expect(y(100)).toBeCloseTo(50, 12);
    expect(logTicks(10, 100000)).toEqual([10, 100, 1000, 10000, 100000]);
    expect(logTicks(100, 1000)).toEqual([100, 200, 500, 1000]);
    expect(linearTicks(0, 89)).toEqual([0, 20, 40, 60, 80]);
  });
});

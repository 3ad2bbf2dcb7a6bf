import { describe, expect, it } from "vitest";
import {
  oedometerParameterRows,
  oedometricModulusSeries,
} from "../../src/results/oedometerParameters.js";
import { monotonicRuns, oedometerPlotSeries } from "../../src/results/oedometerSeries.js";
import { oedometerResult } from "../fixtures.js";

describe("an oedometer result as plot series", () => {
  const { strain, voidRatio } = oedometerPlotSeries(oedometerResult);
  const soft = oedometerResult.stages.filter((stage) => stage.soft_grains);

  it("has one loading branch in % strain against stress in kPa", () => {
    const branch = strain[0];
    expect(branch.label).toBe("loading");
    expect(branch.x).toEqual(oedometerResult.stages.map((stage) => stage.stress_kPa));
    expect(branch.y.at(-1)).toBeCloseTo(36.594469634, 6);
    expect(voidRatio[0].y[0]).toBeCloseTo(0.21361067, 7);
  });

  it("marks every stage where the grains are too soft, negative void ratios included", () => {
    expect(soft.length).toBeGreaterThan(0);
    const marker = voidRatio.find((series) => series.role === "marker");
    expect(marker.x).toEqual(soft.map((stage) => stage.stress_kPa));
    expect(marker.y.at(-1)).toBeLessThan(0);
    expect(strain.find((series) => series.role === "marker").y).toHaveLength(soft.length);
  });

  it("splits an unload–reload loop into branches that each rise in stress", () => {
    expect(monotonicRuns([1, 2, 4, 2, 1, 2, 4, 8])).toEqual([
      { start: 0, end: 2, direction: 1 },
      { start: 2, end: 4, direction: -1 },
      { start: 4, end: 7, direction: 1 },
    ]);
    const stages = [1, 2, 4, 2, 1, 2, 4, 8].map((stress, k) => ({
      stress_kPa: stress,
      strain: k / 100,
      void_ratio: 0.2,
    }));
    const series = oedometerPlotSeries({ stages }).strain;
    expect(series.map((one) => one.label)).toEqual(["loading", "unloading", "reloading"]);
    expect(series[1].x).toEqual([1, 2, 4]);
    expect(series[1].y).toEqual([4, 3, 2]);
  });
});

describe("the oedometer's parameters", () => {
  it("reports the indices, σp and Janbu's law", () => {
    const rows = Object.fromEntries(
      oedometerParameterRows(oedometerResult).map((row) => [row.key, row.value]),
    );
    expect(rows.kappa).toBeCloseTo(0.008178, 6);
    expect(rows.lambda_strain).toBeCloseTo(0.328411, 6);
    expect(rows.preconsolidation_kPa).toBeCloseTo(1423.665, 3);
    expect(rows.janbu_K).toBeCloseTo(167.913, 3);
    expect(rows.janbu_n).toBeCloseTo(0.347081, 6);
  });

  it("draws Janbu's law E_oed = p_a K (σ/p_a)^n over the measured modulus", () => {
    const [measured, law] = oedometricModulusSeries(oedometerResult);
    expect(measured.y[0]).toBeCloseTo(6.336402, 6);
    const { K, n, p_a_kPa: pa } = oedometerResult.janbu;
    const sigma = measured.x[0];
    expect(law.y[0]).toBeCloseTo((pa * K * (sigma / pa) ** n) / 1000, 12);
    expect(law.y[0]).toBeCloseTo(3.8646, 3);
  });
});

describe("an oedometer with an unload–reload loop", () => {
  it("also reports its unloading index", () => {
    const rows = oedometerParameterRows({ ...oedometerResult, kappa_unload: 0.0235 });
    expect(rows.map((row) => row.key).slice(0, 3)).toEqual(["kappa", "lambda", "kappa_unload"]);
    expect(oedometerParameterRows(oedometerResult).some((row) => row.key === "kappa_unload")).toBe(
      false,
    );
  });
});

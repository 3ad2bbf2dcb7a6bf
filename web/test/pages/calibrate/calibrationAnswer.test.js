import { describe, expect, it } from "vitest";
import { answerCsv } from "../../../src/pages/calibrate/answerCsv.js";
import {
  intervalOf,
  parameterRows,
  targetRows,
} from "../../../src/pages/calibrate/answerTargets.js";
import {
  NO_VALUE_COLOUR,
  candidatePlotModel,
  errorColour,
} from "../../../src/pages/calibrate/candidateMap.js";
import { bandGeometry } from "../../../src/pages/calibrate/toleranceBand.js";
import { summariseTargets } from "../../../src/lists/targetSummary.js";
import { verifyingRunIds } from "../../../src/pages/calibrate/verificationSeries.js";

// An answer in the server's form (service/src/calibration_spec.cpp calibrationAnswer).
const request = {
  test: "biaxial",
  targets: { friction_deg: 28, E_MPa: 25, E_definition: "E50", reference_confining_kPa: 100 },
  tolerances: { friction_deg: 1.5, E_relative: 0.15, poisson: 0.05 },
  bounds: {
    friction_deg: [5, 60],
    E_MPa: [100, 10000],
    poisson: [0.25, 0.25],
    rolling_resistance: [0, 0],
  },
};
const answer = {
  status: "converged",
  parameters: { friction_deg: 21.5, E_MPa: 1234.5, poisson: 0.25, rolling_resistance: 0 },
  predicted: { friction_deg: 28.2, E_MPa: 24.0 },
  verified: { friction_deg: 27.6, E_MPa: 26.0 },
  scatter: { friction_deg: 0.8, E_MPa: 1.4 },
  error: { friction_deg: -0.4, E_MPa: 0.04 },
  within_tolerance: { friction_deg: true, E_MPa: true },
  reachable: { friction_deg: true, E_MPa: true },
  relaxed: [],
  verification: [
    {
      seed: 1,
      confining_kPa: 100,
      ok: true,
      friction_deg: 27.0,
      E50_MPa: 25.0,
      E_initial_MPa: 40,
      poisson: 0.3,
    },
    {
      seed: 2,
      confining_kPa: 100,
      ok: true,
      friction_deg: 28.2,
      E50_MPa: 27.0,
      E_initial_MPa: 44,
      poisson: 0.31,
    },
    { seed: 3, confining_kPa: 100, ok: false, reason: "lost a particle" },
  ],
  run_ids: [4, 5, 6, 7, 8],
};

describe("an answer per target", () => {
  const rows = targetRows(answer, request);

  it("has the targets asked for, with their tolerance band in their own units", () => {
    expect(rows.map((r) => r.name)).toEqual(["friction_deg", "E_MPa"]);
    expect(rows[0]).toMatchObject({ asked: 28, tolerance: 1.5, lower: 26.5, upper: 29.5 });
    // E's tolerance is relative: 15 % of 25 MPa.
    expect(rows[1].tolerance).toBeCloseTo(3.75, 12);
    expect(rows[1].label).toBe("Young's modulus E50");
  });

  it("keeps each usable replicate by the target's definition", () => {
    expect(rows[0].replicates).toEqual([27.0, 28.2]);
    expect(rows[1].replicates).toEqual([25.0, 27.0]);
    const initial = targetRows(answer, {
      ...request,
      targets: { ...request.targets, E_definition: "initial" },
    });
    expect(initial[1].replicates).toEqual([40, 44]);
    expect(rows[0]).toMatchObject({
      predicted: 28.2,
      verified: 27.6,
      scatter: 0.8,
      within: true,
      count: 2,
    });
  });

  it("gives the parameters, fixed ones said, intervals when the answer has them", () => {
    const params = parameterRows(answer, request);
    expect(params.map((p) => [p.name, p.value, p.fixed])).toEqual([
      ["friction_deg", 21.5, false],
      ["E_MPa", 1234.5, false],
      ["poisson", 0.25, true],
      ["rolling_resistance", 0, true],
    ]);
    expect(params[0].interval).toBeNull();
    const withIntervals = parameterRows(
      { ...answer, intervals: { friction_deg: { lower: 19, upper: 24 } } },
      request,
    );
    expect(withIntervals[0].interval).toEqual([19, 24]);
    expect(intervalOf([1, 2])).toEqual([1, 2]);
    expect(intervalOf("x")).toBeNull();
  });

  it("draws the band where the tolerance is and every replicate inside the strip", () => {
    const g = bandGeometry(rows[0]);
    expect(g.domain[0]).toBeLessThan(26.5);
    expect(g.domain[1]).toBeGreaterThan(29.5);
    expect(g.band.x).toBeCloseTo(g.x(26.5), 9);
    expect(g.band.width).toBeCloseTo(g.x(29.5) - g.x(26.5), 9);
    expect(g.replicates).toHaveLength(2);
    expect(g.replicates[0]).toBeLessThan(g.asked);
    expect(g.replicates[1]).toBeGreaterThan(g.asked);
    expect(g.spread[0]).toBeCloseTo(g.x(26.8), 9);
  });

  it("writes parameters, targets and replicates as CSV tables", () => {
    const csv = answerCsv(answer, request).split("\n");
    expect(csv[0]).toBe("parameter,value,interval_lower,interval_upper,unit");
    expect(csv[1]).toBe("friction_deg,21.5,,,°");
    expect(csv).toContain("friction_deg,28,26.5,29.5,28.2,27.6,0.8,2,true,°");
    expect(csv).toContain("3,100,false,,,,,,,lost a particle");
  });

  it("summarises the request in a line", () => {
    expect(summariseTargets(request)).toBe(
      "φ_peak 28 ± 1.5°, E50 25 MPa ± 15 % at σ_c = 100 kPa (biaxial)",
    );
  });
});

describe("an answer by E50^ref and m", () => {
  const byM = {
    ...request,
    targets: { ...request.targets, m: 0.45, second_confining_kPa: 400 },
    tolerances: { ...request.tolerances, m: 0.04 },
  };
  const withM = {
    ...answer,
    verification: [
      { ...answer.verification[0], m: 0.41 },
      { ...answer.verification[1], m: 0.47 },
      answer.verification[2],
    ],
    verified: { ...answer.verified, m: 0.44 },
  };

  it("has a row for m with its absolute tolerance and each packing's paired m", () => {
    const rows = targetRows(withM, byM);
    expect(rows.map((r) => r.name)).toEqual(["friction_deg", "E_MPa", "m"]);
    expect(rows[2]).toMatchObject({ asked: 0.45, tolerance: 0.04, verified: 0.44, count: 2 });
    expect(rows[2].lower).toBeCloseTo(0.41, 12);
    expect(rows[2].replicates).toEqual([0.41, 0.47]);
  });

  it("names m and its second stress in the summary", () => {
    expect(summariseTargets(byM)).toBe(
      "φ_peak 28 ± 1.5°, E50 25 MPa ± 15 %, m 0.45 ± 0.04 (σ₂ 400 kPa) at σ_c = 100 kPa (biaxial)",
    );
  });
});

describe("an answer by the dilatancy angle ψ", () => {
  const byPsi = {
    ...request,
    targets: { ...request.targets, psi_deg: 14 },
    tolerances: { ...request.tolerances, psi_deg: 1.5 },
  };
  const withPsi = {
    ...answer,
    verification: [
      { ...answer.verification[0], psi_deg: 13.2 },
      { ...answer.verification[1], psi_deg: 14.9 },
      { ...answer.verification[2], psi_deg: null },
    ],
    verified: { ...answer.verified, psi_deg: 14.05 },
    within_tolerance: { ...answer.within_tolerance, psi_deg: true },
  };

  it("has a row for ψ in degrees with its absolute tolerance and each packing's ψ", () => {
    const rows = targetRows(withPsi, byPsi);
    expect(rows.map((r) => r.name)).toEqual(["friction_deg", "E_MPa", "psi_deg"]);
    expect(rows[2]).toMatchObject({
      label: "Dilatancy angle ψ",
      unit: "°",
      asked: 14,
      tolerance: 1.5,
      lower: 12.5,
      upper: 15.5,
      verified: 14.05,
      within: true,
      count: 2,
    });
    expect(rows[2].replicates).toEqual([13.2, 14.9]);
  });

  it("takes the contract's 2° when the request gives no ψ tolerance", () => {
    const rows = targetRows(withPsi, { ...byPsi, tolerances: { friction_deg: 1.5 } });
    expect(rows[2].tolerance).toBe(2);
  });

  it("names ψ in the summary", () => {
    expect(summariseTargets(byPsi)).toBe(
      "φ_peak 28 ± 1.5°, E50 25 MPa ± 15 %, ψ 14 ± 1.5° at σ_c = 100 kPa (biaxial)",
    );
  });
});

describe("an answer by E_oed^ref", () => {
  const byOedometer = {
    ...request,
    targets: { ...request.targets, E_oed_MPa: 16 },
    tolerances: { ...request.tolerances, E_oed_relative: 0.08 },
  };
  const withOedometer = {
    ...answer,
    verification: [
      { ...answer.verification[0], E_oed_MPa: 15.4 },
      { ...answer.verification[1], E_oed_MPa: 16.6 },
      answer.verification[2],
    ],
    verified: { ...answer.verified, E_oed_MPa: 16 },
  };

  it("has an E_oed row with its relative tolerance and each packing's E_oed^ref", () => {
    const rows = targetRows(withOedometer, byOedometer);
    expect(rows.map((r) => r.name)).toEqual(["friction_deg", "E_MPa", "E_oed_MPa"]);
    expect(rows[2]).toMatchObject({ asked: 16, unit: "MPa", verified: 16, count: 2 });
    expect(rows[2].tolerance).toBeCloseTo(1.28, 12);
    expect(rows[2].lower).toBeCloseTo(14.72, 12);
    expect(rows[2].replicates).toEqual([15.4, 16.6]);
  });

  it("names E_oed and its tolerance in the summary", () => {
    expect(summariseTargets(byOedometer)).toBe(
      "φ_peak 28 ± 1.5°, E50 25 MPa ± 15 %, E_oed 16 MPa ± 8 % at σ_c = 100 kPa (biaxial)",
    );
  });
});

describe("the candidates map", () => {
  const candidates = [
    { friction_deg: 10, E_MPa: 500, error: 4.2, runs: 1, run_ids: [4], within_tolerance: false },
    {
      friction_deg: 21.5,
      E_MPa: 1234.5,
      error: 0.6,
      runs: 3,
      run_ids: [6, 7, 8],
      within_tolerance: true,
    },
    { friction_deg: 55, E_MPa: 9000, error: null, runs: 1, run_ids: [5], within_tolerance: false },
  ];

  it("spans the bounds searched and marks the answer", () => {
    const model = candidatePlotModel(candidates, request.bounds, answer.parameters);
    expect(model.frictionDomain).toEqual([5, 60]);
    expect(model.modulusDomain).toEqual([100, 10000]);
    expect(model.points.map((p) => p.answer)).toEqual([false, true, false]);
    expect(model.points[1].runs).toBe(3);
  });

  it("colours by error: green within tolerance, red far off, grey without a value", () => {
    expect(errorColour(0.6)).toBe(errorColour(1));
    expect(errorColour(0.6)).not.toBe(errorColour(4.2));
    expect(errorColour(100)).toBe(errorColour(10));
    expect(errorColour(null)).toBe(NO_VALUE_COLOUR);
    const [r, g] = errorColour(10).match(/\d+/g).map(Number);
    expect(r).toBeGreaterThan(g);
  });

  it("falls back on the points' own span when a bound fixes the parameter", () => {
    const model = candidatePlotModel(candidates, { friction_deg: [30, 30], E_MPa: [800, 800] });
    expect(model.frictionDomain).toEqual([10, 55]);
    expect(model.modulusDomain).toEqual([500, 9000]);
  });

  it("finds the verifying runs at the answer's parameters", () => {
    const withRest = candidates.map((c) => ({ poisson: 0.25, rolling_resistance: 0, ...c }));
    expect(verifyingRunIds(withRest, answer.parameters)).toEqual([6, 7, 8]);
    expect(verifyingRunIds(withRest, { ...answer.parameters, E_MPa: 1 })).toEqual([]);
  });
});

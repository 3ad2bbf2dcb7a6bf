import { describe, expect, it } from "vitest";
import { modulusName } from "../../../src/lists/targetSummary.js";
import { SCHEMAS } from "../../../src/contract/openapi.js";
import { calibrationFieldsFor } from "../../../src/pages/calibrate/calibrationFields.js";
import {
  parameterRows,
  replicateValue,
  sensitivityTable,
  settlingAdvice,
  verdictOf,
} from "../../../src/pages/calibrate/answerTargets.js";

// The uncertainty and verdict fields an answer may carry (intervals of the plausible region, its
// most probable point, sensitivities, per-target verdicts): the view shows them when present.
const request = {
  targets: { friction_deg: 30, E_MPa: 20, E_definition: "E50" },
  tolerances: { friction_deg: 1, E_relative: 0.1 },
  bounds: {
    friction_deg: [0, 89],
    E_MPa: [10, 100000],
    poisson: [0.25, 0.25],
    rolling_resistance: [0, 0],
  },
};
const answer = {
  status: "unsettled",
  request,
  parameters: { friction_deg: 27, E_MPa: 900, poisson: 0.25, rolling_resistance: 0 },
  verified: { friction_deg: 29.4, E_MPa: 21 },
  verdicts: {
    friction_deg: {
      settled: "unsettled",
      standard_error: 0.6,
      replicates_to_settle: 7,
      grains_to_settle: 9000,
    },
    E_MPa: { settled: "within", standard_error: 0.4, replicates_to_settle: 0 },
  },
  uncertainty: {
    level: 0.9,
    intervals: {
      friction_deg: {
        free: true,
        lower: 22,
        upper: 33,
        at_lower_bound: false,
        at_upper_bound: false,
        pinned_by: "friction_deg",
      },
      E_MPa: { free: true, lower: 700, upper: 1100, at_lower_bound: false, at_upper_bound: true },
      poisson: { free: false, lower: 0.25, upper: 0.25 },
    },
    best: { friction_deg: 28, E_MPa: 880, poisson: 0.25, rolling_resistance: 0 },
    sensitivities: {
      friction_deg: {
        friction_deg: { derivative: 0.3, unit: "deg/deg", tolerances_per_step: 0.3 },
      },
      E_MPa: {
        friction_deg: { derivative: 0.2, unit: "MPa/deg", tolerances_per_step: 0.1 },
        E_MPa: { derivative: 0.01, unit: "MPa/MPa", tolerances_per_step: 0.9 },
      },
    },
  },
};

describe("an answer's uncertainty", () => {
  it("gives each parameter its interval, the most probable point and what pins it", () => {
    const rows = parameterRows(answer, request);
    expect(rows[0]).toMatchObject({
      interval: [22, 33],
      best: 28,
      pinnedBy: "friction_deg",
      fixed: false,
    });
    expect(rows[1]).toMatchObject({ interval: [700, 1100], openAbove: true, openBelow: false });
    expect(rows[2].fixed).toBe(true);
  });

  it("reads the verdicts and says what would settle an unsettled target", () => {
    expect(verdictOf(answer, "E_MPa")).toMatchObject({ settled: "within", standardError: 0.4 });
    expect(verdictOf({}, "E_MPa")).toBeNull();
    expect(settlingAdvice(answer)).toEqual([
      "Peak friction angle φ_peak: the packings scatter too much to tell whether it is met; " +
        "7 replicate packings or samples of about 9000 grains would settle it.",
    ]);
  });

  it("tables the sensitivities per target and parameter", () => {
    const table = sensitivityTable(answer);
    expect(table.parameters).toEqual(["friction_deg", "E_MPa"]);
    expect(table.rows[1]).toEqual({
      target: "E_MPa",
      cells: [
        { value: 0.1, derivative: 0.2, unit: "MPa/deg" },
        { value: 0.9, derivative: 0.01, unit: "MPa/MPa" },
      ],
    });
    expect(table.rows[0].cells[1].value).toBeNull();
    expect(sensitivityTable({ status: "converged" })).toBeNull();
  });
});

describe("the target definitions", () => {
  it("offers a definition only where the server declares it, with its choices", () => {
    // The targets are one component that every variant of the request refers to.
    const targets = SCHEMAS["CalibrationRequest.targets"];
    const { poisson_definition: _left, ...declared } = targets.properties;
    const schemas = {
      ...SCHEMAS,
      "CalibrationRequest.targets": { ...targets, properties: declared },
    };
    const fields = calibrationFieldsFor("biaxial", schemas);
    const friction = fields.find((field) => field.pointer === "/targets/friction_definition");
    expect(friction.choices.map(([value]) => value)).toEqual([
      "measured_peak",
      "fitted_peak",
      "residual",
    ]);
    expect(friction.start).toBe("fitted_peak");
    expect(fields.some((field) => field.pointer === "/targets/poisson_definition")).toBe(false);
    expect(
      calibrationFieldsFor("biaxial").some((f) => f.pointer.endsWith("poisson_definition")),
    ).toBe(true);
  });

  it("reads each replicate under the request's definition", () => {
    const ur = { targets: { E_MPa: 60, E_definition: "E_ur" } };
    expect(replicateValue({ E_ur_MPa: 61, E50_MPa: 20 }, "E_MPa", ur)).toBe(61);
    expect(replicateValue({ E_MPa: 59, E_ur_MPa: 61 }, "E_MPa", ur)).toBe(59);
    expect(
      replicateValue({ E_initial_MPa: 40 }, "E_MPa", { targets: { E_definition: "initial" } }),
    ).toBe(40);
    expect(modulusName(ur)).toBe("E_ur");
  });
});

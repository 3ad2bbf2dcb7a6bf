import { describe, expect, it } from "vitest";
import { generatedSchemas as schemas } from "../../generatedContract.js";
import { SMOOTH_SPHERE_FRICTION_LIMIT_DEG } from "../../../src/pages/calibrate/calibrationFields.js";
import {
  buildCalibrationRequest,
  calibrationValuesFromRequest,
  defaultCalibrationValues,
  needsRollingResistance,
  withCalibrationTest,
} from "../../../src/pages/calibrate/calibrationRequest.js";
import { withFieldTexts as edited } from "../../../src/forms/requestBuilder.js";

describe("the calibration request builder", () => {
  it("sends the README's example request from the defaults", () => {
    const { request, errors } = buildCalibrationRequest(
      defaultCalibrationValues("biaxial", schemas),
      schemas,
    );
    expect(errors).toEqual([]);
    expect(request.targets).toEqual({
      friction_deg: 32,
      E_MPa: 20,
      E_definition: "E50",
      reference_confining_kPa: 100,
      poisson: 0.3,
      // A target the form leaves blank is sent as the contract's null: not a target.
      residual_friction_deg: null,
      psi_deg: null,
      m: null,
      // m's second stress left blank: the server's 4 x reference.
      second_confining_kPa: null,
      E_oed_MPa: null,
      // The definitions the server declares, with its defaults.
      friction_definition: "fitted_peak",
      poisson_definition: "secant50",
    });
    expect(request.tolerances).toEqual({
      friction_deg: 1,
      E_relative: 0.1,
      poisson: 0.05,
      psi_deg: 2,
      m: 0.05,
      E_oed_relative: 0.1,
    });
    expect(request.bounds).toEqual({
      friction_deg: [0, 89],
      E_MPa: [10, 100000],
      poisson: [0.25, 0.25],
      // The form starts from the example's open rolling resistance (the contract's example):
      // 32° at D_r 0.9 in plane strain needs it.
      rolling_resistance: [0, 0.3],
    });
    expect(request.budget).toEqual({ max_runs: 60, max_minutes: 15, replicates: 3 });
    expect(request.sample).toMatchObject({ width_mm: 50, height_mm: 100, relative_density: 0.9 });
    expect(request.sample.grading.diameters_mm).toEqual([0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4]);
    expect(request.sample).not.toHaveProperty("depth_mm");
    // null: the server's choice (0.10, or 0.25 with a residual target), as the contract says.
    expect(request.axial_strain_max).toBeNull();
  });

  it("sends the targets left blank as not targets and refuses a request with none", () => {
    const values = edited(defaultCalibrationValues("biaxial", schemas), {
      "/targets/E_MPa": "",
      "/targets/poisson": " ",
    });
    const { request } = buildCalibrationRequest(values, schemas);
    expect(request.targets).toMatchObject({
      friction_deg: 32,
      E_MPa: null,
      poisson: null,
      residual_friction_deg: null,
    });
    const none = edited(values, { "/targets/friction_deg": "" });
    expect(buildCalibrationRequest(none, schemas).errors).toContainEqual({
      pointer: "/targets",
      message: "give at least one target",
    });
  });

  it("reads decimal commas, one value for fixed bounds, and names a bad entry", () => {
    const values = edited(defaultCalibrationValues("biaxial", schemas), {
      "/targets/poisson": "0,28",
      "/bounds/rolling_resistance": "0; 0,3",
      "/bounds/poisson": "0.2",
      "/bounds/E_MPa": "100, abc",
      "/budget/replicates": "2.5",
    });
    const { request, errors } = buildCalibrationRequest(values, schemas);
    expect(request.targets.poisson).toBe(0.28);
    expect(request.bounds.rolling_resistance).toEqual([0, 0.3]);
    expect(request.bounds.poisson).toEqual([0.2, 0.2]);
    expect(errors).toEqual([
      { pointer: "/bounds/E_MPa/1", message: '"abc" is not a number' },
      { pointer: "/budget/replicates", message: "must be a whole number" },
    ]);
  });

  it("follows the 3D sample defaults for a triaxial test unless they were edited", () => {
    const values = edited(defaultCalibrationValues("biaxial", schemas), {
      "/sample/height_mm": "80",
    });
    const triaxial = withCalibrationTest(values, "triaxial", schemas);
    const { request } = buildCalibrationRequest(triaxial, schemas);
    expect(request.test).toBe("triaxial");
    expect(request.sample).toMatchObject({
      width_mm: 15,
      height_mm: 80,
      depth_mm: 15,
      relative_density: 0.9,
    });
  });

  it("reads a stored request back into the form", () => {
    const stored = {
      test: "biaxial",
      targets: { E_MPa: 25, E_definition: "initial", reference_confining_kPa: 200 },
      tolerances: { friction_deg: 1.5, E_relative: 0.15, poisson: 0.05 },
      bounds: { friction_deg: [5, 60], E_MPa: [100, 10000] },
      budget: { max_runs: 30, max_minutes: 10, replicates: 2 },
      sample: {
        width_mm: 15,
        height_mm: 30,
        porosity: 0.18,
        grading: { diameters_mm: [1, 2], passing_percent: [40, 100], kind: "continuous" },
      },
    };
    const values = calibrationValuesFromRequest(stored, schemas);
    expect(values.fields["/targets/friction_deg"]).toBe("");
    expect(values.fields["/targets/E_definition"]).toBe("initial");
    expect(values.fields["/bounds/E_MPa"]).toBe("100, 10000");
    expect(values.grading).toEqual([
      ["1", "40"],
      ["2", "100"],
    ]);
    const again = buildCalibrationRequest(values, schemas).request;
    // What was stored, and the declared definitions it left to their defaults.
    expect(again.targets).toEqual({
      ...stored.targets,
      friction_deg: null,
      residual_friction_deg: null,
      poisson: null,
      psi_deg: null,
      m: null,
      second_confining_kPa: null,
      E_oed_MPa: null,
      friction_definition: "fitted_peak",
      poisson_definition: "secant50",
    });
    expect(again.budget).toEqual(stored.budget);
    expect(again.sample.grading).toEqual(stored.sample.grading);
    // A porosity given without a relative density asked for none: the request says so again.
    expect(again.sample.porosity).toBe(0.18);
    expect(again.sample.relative_density).toBe(null);
  });

  it("says when a friction target needs rolling resistance", () => {
    const limit = SMOOTH_SPHERE_FRICTION_LIMIT_DEG;
    const steep = edited(defaultCalibrationValues("biaxial", schemas), {
      "/targets/friction_deg": "45",
      "/bounds/rolling_resistance": "0, 0",
    });
    expect(needsRollingResistance(steep, limit)).toBe(true);
    const opened = edited(steep, { "/bounds/rolling_resistance": "0, 0.3" });
    expect(needsRollingResistance(opened, limit)).toBe(false);
    // The form's start (the README's example) has it open already; closed, its 32° needs it.
    expect(needsRollingResistance(defaultCalibrationValues("biaxial", schemas), limit)).toBe(false);
    const closed = edited(defaultCalibrationValues("biaxial", schemas), {
      "/bounds/rolling_resistance": "0, 0",
    });
    expect(needsRollingResistance(closed, limit)).toBe(true);
    const modest = edited(closed, { "/targets/friction_deg": "28" });
    expect(needsRollingResistance(modest, limit)).toBe(false);
  });
});

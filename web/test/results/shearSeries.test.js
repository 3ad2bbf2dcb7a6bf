import { describe, expect, it } from "vitest";
import { alignSeries } from "../../src/results/alignSeries.js";
import { envelopeLine, mohrCircle, mohrCoulombSeries } from "../../src/results/mohrCoulomb.js";
import { envelopeRows, shearParameterRows } from "../../src/results/shearParameters.js";
import { shearPlotSeries } from "../../src/results/shearSeries.js";
import { biaxialResult } from "../fixtures.js";

describe("a biaxial result as plot series", () => {
  const { deviator, volumetric } = shearPlotSeries(biaxialResult);

  it("has a measured line and a fitted one per confining stress", () => {
    expect(deviator.map((s) => [s.label, s.role, s.stage])).toEqual([
      ["σ₃ = 50 kPa", "data", 0],
      ["σ₃ = 50 kPa (fit)", "model", 0],
      ["σ₃ = 100 kPa", "data", 1],
      ["σ₃ = 100 kPa (fit)", "model", 1],
    ]);
    expect(volumetric).toHaveLength(4);
  });

  it("plots strains in % and the deviator in kPa, as measured", () => {
    const curve = biaxialResult.stages[0].curve;
    const data = deviator[0];
    expect(data.x).toHaveLength(curve.axial_strain.length);
    expect(data.x[1]).toBeCloseTo(curve.axial_strain[1] * 100, 12);
    expect(data.y).toEqual(curve.q_kPa);
    expect(volumetric[0].y.at(-1)).toBeCloseTo(curve.volumetric_strain.at(-1) * 100, 12);
  });

  it("draws the model from zero to the last measured strain", () => {
    const model = deviator[1];
    const lastStrain = biaxialResult.stages[0].curve.axial_strain.at(-1);
    expect(model.x[0]).toBe(0);
    expect(model.y[0]).toBe(0);
    expect(model.x.at(-1)).toBeCloseTo(lastStrain * 100, 12);
    expect(Math.max(...model.y)).toBeCloseTo(biaxialResult.stages[0].peak.q_kPa, 1);
  });

  it("leaves out the model of a stage whose fit failed, and stages that never sheared", () => {
    const failed = structuredClone(biaxialResult);
    failed.stages[1].fits = { deviator: { model: "failed" } };
    failed.stages.push({ confining_kPa: 500, status: "failed", reason: "particle lost" });
    const series = shearPlotSeries(failed);
    expect(series.deviator.map((s) => s.label)).toEqual([
      "σ₃ = 50 kPa",
      "σ₃ = 50 kPa (fit)",
      "σ₃ = 100 kPa",
    ]);
    expect(series.volumetric.map((s) => s.label)).toEqual([
      "σ₃ = 50 kPa",
      "σ₃ = 50 kPa (fit)",
      "σ₃ = 100 kPa",
    ]);
  });

  it("aligns onto one x axis for the chart, with gaps where a series has no point", () => {
    const { x, ys } = alignSeries(deviator);
    expect(ys).toHaveLength(4);
    expect(x.every((value, k) => k === 0 || value > x[k - 1])).toBe(true);
    for (const [k, one] of deviator.entries())
      expect(ys[k].filter((v) => v !== null)).toHaveLength(new Set(one.x).size);
  });
});

describe("the Mohr–Coulomb plot", () => {
  it("draws the upper half circle from σ3 to σ1 with σ increasing", () => {
    const { x, y } = mohrCircle(100, 300, 4);
    expect(x[0]).toBeCloseTo(100, 10);
    expect(x.at(-1)).toBeCloseTo(300, 10);
    expect(x[2]).toBeCloseTo(200, 10);
    expect(y[2]).toBeCloseTo(100, 10);
    expect(x.every((value, k) => k === 0 || value > x[k - 1])).toBe(true);
  });

  it("has the envelope τ = c + σ tan φ", () => {
    const line = envelopeLine({ friction_angle_deg: 45, cohesion_kPa: 10 }, 200);
    expect(line.x).toEqual([0, 200]);
    expect(line.y[0]).toBe(10);
    expect(line.y[1]).toBeCloseTo(210, 10);
    expect(envelopeLine(undefined, 200)).toBeNull();
  });

  it("draws each peak circle tangent to the peak envelope regressed over them", () => {
    const series = mohrCoulombSeries(biaxialResult);
    expect(series.map((s) => s.role)).toEqual(["circle", "circle", "envelope", "envelope"]);
    const { friction_angle_deg: phi, cohesion_kPa: c } = biaxialResult.envelope.peak;
    const angle = (phi * Math.PI) / 180;
    for (const stage of biaxialResult.stages) {
      const centre = stage.confining_kPa + stage.peak.q_kPa / 2;
      const distance = c * Math.cos(angle) + centre * Math.sin(angle);
      expect(distance).toBeCloseTo(stage.peak.q_kPa / 2, 1);
    }
  });
});

describe("the reported parameters", () => {
  it("reads each row off the stage, in the units of its label", () => {
    const rows = Object.fromEntries(shearParameterRows("biaxial").map((row) => [row.key, row]));
    const stage = biaxialResult.stages[0];
    expect(rows.peak_friction_deg.value(stage)).toBeCloseTo(29.7015, 4);
    expect(rows.peak_axial_strain.value(stage)).toBeCloseTo(2.6122, 4);
    expect(rows.E_initial_MPa.value(stage)).toBeCloseTo(28.2426, 4);
    expect(rows.E50_MPa.value(stage)).toBeCloseTo(14.0221, 4);
    expect(rows.young_modulus_MPa.value(stage)).toBeCloseTo(27.0256, 4);
    expect(rows.deviator_r2.value(stage)).toBeCloseTo(0.8965, 4);
    expect(rows.max_inertial_number.value(stage)).toBeCloseTo(8.85e-4, 6);
    expect(rows.E_initial_MPa.label).toMatch(/plane strain/);
    expect(
      shearParameterRows("triaxial").find((row) => row.key === "E_initial_MPa").label,
    ).not.toMatch(/plane strain/);
  });

  it("lists the peak and residual envelopes", () => {
    expect(envelopeRows(biaxialResult)).toEqual([
      {
        name: "peak",
        friction_deg: 29.160328058298123,
        cohesion_kPa: 0.933529673415779,
        r2: 1,
        tests: 2,
        note: "",
      },
      {
        name: "residual",
        friction_deg: 17.352792434231617,
        cohesion_kPa: 0.5743910178775731,
        r2: 1,
        tests: 2,
        note: "",
      },
    ]);
  });
});

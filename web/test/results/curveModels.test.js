import { describe, expect, it } from "vitest";
import { deviatorModel, strainGrid, volumetricModel } from "../../src/results/curveModels.js";
import { biaxialResult } from "../fixtures.js";

describe("the deviator model q = ε/(1/E_h + ε/σ_res) + c ε exp(−(ε/b)^a)", () => {
  const fit = { E_h_kPa: 20000, sigma_res_kPa: 100, c_kPa: 5000, a: 1, b: 0.02 };

  it("matches points worked by hand", () => {
    const q = deviatorModel(fit);
    expect(q(0)).toBe(0);
    // 0.02/(5e-5 + 2e-4) = 80, plus 5000 · 0.02 · e^−1 = 36.78794
    expect(q(0.02)).toBeCloseTo(116.78794, 4);
    // 0.01/(5e-5 + 1e-4) = 66.66667, plus 50 · e^−0.5 = 30.32653
    expect(q(0.01)).toBeCloseTo(96.9932, 4);
    // a = 2: 50 · e^−0.25 = 38.94004
    expect(deviatorModel({ ...fit, a: 2 })(0.01)).toBeCloseTo(105.60671, 4);
  });

  it("is the plain hyperbola without softening, and linear without an asymptote", () => {
    expect(deviatorModel({ ...fit, c_kPa: 0 })(0.02)).toBeCloseTo(80, 10);
    expect(deviatorModel({ E_h_kPa: 20000, sigma_res_kPa: null, c_kPa: 0 })(0.01)).toBeCloseTo(
      200,
      10,
    );
  });

  it("has no curve without a fit", () => {
    expect(deviatorModel(undefined)).toBeNull();
    expect(deviatorModel({ model: "failed" })).toBeNull();
  });

  it("reproduces the fixture's peak, residual and initial tangent from its own parameters", () => {
    for (const stage of biaxialResult.stages) {
      const q = deviatorModel(stage.fits.deviator);
      expect(q(stage.peak.axial_strain)).toBeCloseTo(stage.peak.q_kPa, 3);
      expect(q(stage.residual.axial_strain)).toBeCloseTo(stage.residual.q_kPa, 3);
      const tangent = q(1e-7) / 1e-7 / 1000;
      expect(tangent).toBeCloseTo(stage.fits.deviator.initial_tangent_modulus_MPa, 2);
    }
  });
});

describe("the volumetric model εv = ε/(1/s + ε/εv_res) + h ε exp(−(ε/g)^f)", () => {
  const fit = { s: -1, ev_res: -0.05, h: 2, g: 0.02, f: 1 };

  it("matches points worked by hand", () => {
    const ev = volumetricModel(fit);
    // 0.02/(−1 − 0.4) = −0.0142857, plus 2 · 0.02 · e^−1 = 0.0147152
    expect(ev(0.02)).toBeCloseTo(0.00042951, 7);
    // 0.1/(−1 − 2) = −0.0333333, plus 0.2 · e^−5 = 0.0013476
    expect(ev(0.1)).toBeCloseTo(-0.0319857, 6);
  });

  it("starts with the slope s + h the server reports", () => {
    for (const stage of biaxialResult.stages) {
      const ev = volumetricModel(stage.fits.volumetric);
      expect(ev(1e-8) / 1e-8).toBeCloseTo(stage.fits.volumetric.initial_slope, 5);
    }
  });
});

describe("the strain grid", () => {
  it("spans zero to the largest strain evenly", () => {
    expect(strainGrid(0.25, 4)).toEqual([0, 0.0625, 0.125, 0.1875, 0.25]);
  });
});

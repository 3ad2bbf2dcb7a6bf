import { describe, expect, it } from "vitest";
import {
  e50Plot,
  envelopePlot,
  hardeningSoilModulus,
  parameterRows,
} from "../../src/results/soilReport.js";

// A soil on HS's law exactly: c = 0, φ' 35°, m 0.5, E50^ref 27, 30, 33 MPa on three packings.
const rad = (deg) => (deg * Math.PI) / 180;
const stresses = [50, 100, 200, 400];
const refs = [27, 30, 33];
const stat = (mean, se, unit = "") => ({ mean, se, sd: se * Math.sqrt(3), packings: 3, unit });
const report = {
  test: "biaxial",
  p_ref_kPa: 100,
  seeds: [1, 2, 3],
  parameters: {
    E50_ref_MPa: stat(30, Math.sqrt(3), "MPa"),
    m: stat(0.5, 0),
    phi_deg: stat(35, 0, "deg"),
    c_kPa: stat(-2, 1, "kPa"),
    R_f: stat(0.85, 0.01),
  },
  packings: refs.map((ref, k) => ({
    seed: k + 1,
    envelope: { phi_deg: 35, c_kPa: 0 },
    E50_law: { ok: true, ref_MPa: ref, m: 0.5 },
    stresses: stresses.map((s) => ({
      confining_kPa: s,
      E50_MPa: ref * (s / 100) ** 0.5,
      peak_friction_deg: 35,
    })),
  })),
};

describe("a soil report read for the page", () => {
  it("takes HS's stress law through E^ref at p_ref, and c < 0 as 0", () => {
    const law = { refModulus: 30, m: 0.5, phiDeg: 35, cKPa: 0, pRefKPa: 100 };
    expect(hardeningSoilModulus(law, 100)).toBeCloseTo(30, 12);
    expect(hardeningSoilModulus(law, 400)).toBeCloseTo(60, 12);
    // With cohesion the bracket is c cos φ + σ3 sin φ.
    const withC = { ...law, cKPa: 10 };
    const k = 10 * Math.cos(rad(35));
    const s = Math.sin(rad(35));
    expect(hardeningSoilModulus(withC, 400)).toBeCloseTo(
      30 * ((k + 400 * s) / (k + 100 * s)) ** 0.5,
      12,
    );
    expect(hardeningSoilModulus({ ...law, cKPa: -5 }, 400)).toBeCloseTo(60, 12);
  });

  it("lists the parameters it has, in order, with mean and standard error", () => {
    const rows = parameterRows(report);
    expect(rows.map((r) => r.key)).toEqual(["E50_ref_MPa", "m", "phi_deg", "c_kPa", "R_f"]);
    expect(rows[0]).toMatchObject({ symbol: "E50^ref", unit: "MPa", mean: 30, packings: 3 });
    expect(rows[0].se).toBeCloseTo(Math.sqrt(3), 12);
  });

  it("draws each packing's E50 points with its fitted law, and the mean law, on log axes", () => {
    const plot = e50Plot(report);
    expect(plot.xLog && plot.yLog).toBe(true);
    const points = plot.series.filter((s) => s.role === "points");
    const fits = plot.series.filter((s) => s.role === "model");
    expect(points).toHaveLength(3);
    expect(fits).toHaveLength(3);
    expect(points[2].x).toEqual(stresses);
    expect(points[2].y[3]).toBeCloseTo(66, 12);
    // Each packing's law passes through its own points: E^ref (σ3/p_ref)^m here.
    fits.forEach((fit, k) =>
      fit.x.forEach((x, i) => expect(fit.y[i]).toBeCloseTo(refs[k] * (x / 100) ** 0.5, 9)),
    );
    expect(fits[0].x[0]).toBeLessThan(50);
    expect(fits[0].x.at(-1)).toBeGreaterThan(400);
    const meanLaw = plot.series.find((s) => s.role === "envelope");
    meanLaw.x.forEach((x, i) => expect(meanLaw.y[i]).toBeCloseTo(30 * (x / 100) ** 0.5, 9));
  });

  it("draws every packing's peak circle under the mean envelope", () => {
    const plot = envelopePlot(report);
    const circles = plot.series.filter((s) => s.role === "circle");
    expect(circles).toHaveLength(12);
    // σ1 = σ3 (1 + sin φ)/(1 − sin φ): the circle of σ3 = 100 kPa spans 100 to σ1, its top the
    // radius.
    const s = Math.sin(rad(35));
    const sigma1 = (100 * (1 + s)) / (1 - s);
    const circle = circles[1];
    expect(circle.x[0]).toBeCloseTo(100, 9);
    expect(circle.x.at(-1)).toBeCloseTo(sigma1, 9);
    expect(Math.max(...circle.y)).toBeCloseTo((sigma1 - 100) / 2, 9);
    const envelope = plot.series.at(-1);
    expect(envelope.role).toBe("envelope");
    expect(envelope.y[0]).toBeCloseTo(-2, 12);
    expect(envelope.y[1] - envelope.y[0]).toBeCloseTo(Math.tan(rad(35)) * envelope.x[1], 9);
  });

  it("draws nothing where the report has no readings", () => {
    expect(e50Plot({ packings: [] }).series).toEqual([]);
    expect(envelopePlot({}).series).toEqual([]);
  });
});

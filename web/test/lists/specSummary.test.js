import { describe, expect, it } from "vitest";
import { summariseSpec } from "../../src/lists/specSummary.js";
import { biaxialResult } from "../fixtures.js";

describe("a run's one-line summary", () => {
  it("names the grains, the sample and the loading", () => {
    expect(summariseSpec(biaxialResult.spec)).toBe(
      "φμ 30°, Eₚ 800 MPa, 20 × 40 mm, n 0.18, σ₃ 50, 100 kPa",
    );
    expect(summariseSpec({ test: "oedometer", stages_kPa: [1, 2, 4] })).toBe(
      "σᵥ 1–4 kPa (3 stages)",
    );
    expect(summariseSpec(null)).toBe("");
  });
});

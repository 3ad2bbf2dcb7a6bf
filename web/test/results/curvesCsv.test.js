import { describe, expect, it } from "vitest";
import { curvesCsv, toCsv } from "../../src/results/curvesCsv.js";
import { curveColumns } from "../../src/contract/curveColumns.js";
import { SCHEMAS } from "../../src/contract/openapi.js";
import { biaxialResult, oedometerResult } from "../fixtures.js";
import { generatedSchemas } from "../generatedContract.js";

const headerOf = (csv) => csv.split("\n")[0].split(",");

describe("curves as CSV", () => {
  it("puts every recorded point of every confining stress on its own row", () => {
    const lines = curvesCsv(biaxialResult, "biaxial", generatedSchemas).trimEnd().split("\n");
    const header = lines[0].split(",");
    expect(header.slice(0, 4)).toEqual([
      "confining_kPa",
      "axial_strain",
      "lateral_strain",
      "volumetric_strain",
    ]);
    expect(header).toContain("q_kPa");
    const points = biaxialResult.stages.reduce(
      (sum, stage) => sum + stage.curve.axial_strain.length,
      0,
    );
    expect(lines).toHaveLength(1 + points);
    const second = lines[2].split(",");
    expect(Number(second[0])).toBe(50);
    expect(Number(second[header.indexOf("q_kPa")])).toBe(biaxialResult.stages[0].curve.q_kPa[1]);
    expect(lines.at(-1).startsWith("100,")).toBe(true);
  });

  it("gives the oedometer one row per stage", () => {
    const lines = curvesCsv(oedometerResult).trimEnd().split("\n");
    expect(lines).toHaveLength(1 + oedometerResult.stages.length);
    const header = lines[0].split(",");
    expect(header[0]).toBe("stage");
    expect(header).toEqual(
      expect.arrayContaining(["stress_kPa", "strain", "void_ratio", "K0", "soft_grains"]),
    );
    expect(lines.at(-1).split(",")[header.indexOf("soft_grains")]).toBe("true");
  });

  it("quotes text with commas, leaves missing values empty, and has nothing for no stages", () => {
    expect(
      toCsv(
        ["a", "b"],
        [
          ['say "x", y', null],
          [Number.NaN, 2],
        ],
      ),
    ).toBe('a,b\n"say ""x"", y",\n,2\n');
    expect(curvesCsv({ test: "biaxial", stages: [] })).toBeNull();
  });

  it("has the document's columns, in its order, for both kinds of curve", () => {
    for (const [kind, result] of [
      ["shear", biaxialResult],
      ["oedometer", oedometerResult],
    ]) {
      const test = kind === "shear" ? "biaxial" : "oedometer";
      const declared = curveColumns(kind, generatedSchemas);
      const header = headerOf(curvesCsv(result, test, generatedSchemas)).slice(1);
      expect(header.slice(0, declared.length)).toEqual(declared);
      // Today's document: its columns when it declares them, else the curve's own keys.
      const today = curveColumns(kind, SCHEMAS);
      const own = kind === "shear" ? Object.keys(result.stages[0].curve) : null;
      const page = headerOf(curvesCsv(result, test)).slice(1);
      if (today) expect(page.slice(0, today.length)).toEqual(today);
      else if (own) expect(page).toEqual(own);
    }
    expect(curveColumns("shear", generatedSchemas)).toHaveLength(13);
  });
});

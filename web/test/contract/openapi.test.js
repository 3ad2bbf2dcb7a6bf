// Reading the contract: a field is found through $ref and oneOf, its facts are read as declared,
// a request's lab-spec part is the LabSpec's, and every field a page presents is one the
// contract declares (a presentation entry naming no field would silently vanish from its form).
import { describe, expect, it } from "vitest";
import { SCHEMAS, fieldFacts, schemaAt } from "../../src/contract/openapi.js";
import { requestFieldSchema } from "../../src/contract/requestSchema.js";
import { resolveFields } from "../../src/forms/fields.js";
import { CALIBRATION_ENTRIES } from "../../src/pages/calibrate/calibrationFields.js";
import { SWEEP_ENTRIES } from "../../src/pages/sweeps/sweepFields.js";
import { generatedSchemas } from "../generatedContract.js";

describe("the contract reader", () => {
  it("follows $ref and picks a oneOf's variant by its constants", () => {
    const lhs = schemaAt(
      generatedSchemas.SweepRequest,
      "/design/runs",
      { "/design/kind": "lhs" },
      generatedSchemas,
    );
    // The server's default, and the smaller design a form starts from.
    expect(lhs).toMatchObject({ type: "integer", default: 20, examples: [12], minimum: 1 });
    const grid = { "/design/kind": "grid" };
    expect(schemaAt(generatedSchemas.SweepRequest, "/design/runs", grid, generatedSchemas)).toBe(
      null,
    );
    // Left out, the variant whose constant is its default.
    expect(
      schemaAt(generatedSchemas.SweepRequest, "/design/E_MPa", {}, generatedSchemas).default,
    ).toEqual([800]);
  });

  it("makes the constant that tells variants apart a choice among them", () => {
    const kind = schemaAt(generatedSchemas.SweepRequest, "/design/kind", {}, generatedSchemas);
    expect(kind).toEqual({ type: "string", enum: ["grid", "lhs"], default: "grid" });
  });

  it("reads a field's facts as declared", () => {
    const facts = fieldFacts(
      schemaAt(generatedSchemas.CalibrationRequest, "/bounds/E_MPa", {}, generatedSchemas),
    );
    expect(facts).toMatchObject({ list: true, pair: true, unit: "MPa", default: [10, 100000] });
    const poisson = fieldFacts(
      schemaAt(generatedSchemas.CalibrationRequest, "/targets/poisson", {}, generatedSchemas),
    );
    // null: not a target, unless the form asks for one (from 0.3).
    expect(poisson).toMatchObject({ example: 0.3, exclusiveMaximum: 0.5, default: null });
    const grains = fieldFacts(requestFieldSchema("CalibrationRequest", "/material/E_MPa"));
    expect(grains).toMatchObject({ unit: "MPa", default: 800, exclusiveMinimum: 0 });
  });

  it("reads a request's sample and grains from the LabSpec of its test", () => {
    const biaxial = requestFieldSchema("CalibrationRequest", "/sample/depth_mm", {
      "/test": "biaxial",
    });
    const triaxial = requestFieldSchema("CalibrationRequest", "/sample/porosity", {
      "/test": "triaxial",
    });
    expect(biaxial).toBe(null);
    // Porosity stands aside for the relative density, which has the default.
    expect(triaxial.default).toBe(null);
    expect(triaxial.minimum).toBe(0.33);
    const density = requestFieldSchema("CalibrationRequest", "/sample/relative_density", {
      "/test": "triaxial",
    });
    expect(density.default).toBe(0.9);
  });

  it.each([
    ["today's document", SCHEMAS],
    ["the generated one", generatedSchemas],
  ])("declares every field the calibration and sweep forms present, in %s", (_, schemas) => {
    const declared = (name, entries, selections) =>
      new Set(
        selections.flatMap((selection) =>
          resolveFields(entries, (pointer) =>
            requestFieldSchema(name, pointer, selection, schemas),
          ).map((field) => field.key),
        ),
      );
    const calibration = declared("CalibrationRequest", CALIBRATION_ENTRIES, [
      { "/test": "biaxial" },
      { "/test": "triaxial" },
    ]);
    expect(CALIBRATION_ENTRIES.filter((e) => !calibration.has(e.pointer))).toEqual([]);
    const sweep = declared("SweepRequest", SWEEP_ENTRIES, [
      { "/design/kind": "grid" },
      { "/design/kind": "lhs" },
    ]);
    expect(SWEEP_ENTRIES.filter((e) => !sweep.has(e.key ?? e.pointer))).toEqual([]);
  });
});

import { describe, expect, it } from "vitest";
import {
  buildSoilRequest,
  defaultSoilValues,
  soilFieldsFor,
  withSoilEdit,
} from "../../../src/pages/soil/soilFields.js";
import { generatedSchemas as schemas } from "../../generatedContract.js";

describe("the soil report form", () => {
  it("starts with the contract's campaign and counts the runs it asks for", () => {
    const values = defaultSoilValues(schemas);
    const { request, errors, runs } = buildSoilRequest(values, schemas);
    expect(errors).toEqual([]);
    expect(request.test).toBe("biaxial");
    // Defaults: three stresses on three packings, each with an oedometer: 3 × (1 + 3) runs.
    expect(runs).toBe(12);

    const edited = withSoilEdit(
      withSoilEdit(values, "/confining_kPa", "25, 50, 100, 200", schemas),
      "/replicates",
      "2",
      schemas,
    );
    const built = buildSoilRequest(edited, schemas);
    expect(built.errors).toEqual([]);
    expect(built.request.confining_kPa).toEqual([25, 50, 100, 200]);
    expect(built.request.replicates).toBe(2);
    expect(built.runs).toBe(10);
  });

  it("has the lab spec's sample fields of the test it shears in", () => {
    const biaxial = soilFieldsFor("biaxial", schemas).map((f) => f.pointer);
    const triaxial = soilFieldsFor("triaxial", schemas).map((f) => f.pointer);
    for (const pointer of [
      "/p_ref_kPa",
      "/oedometer_stages_kPa",
      "/sample/width_mm",
      "/material/E_MPa",
    ])
      expect(biaxial).toContain(pointer);
    expect(biaxial).not.toContain("/sample/depth_mm");
    expect(triaxial).toContain("/sample/depth_mm");
    const pRef = soilFieldsFor("biaxial", schemas).find((f) => f.pointer === "/p_ref_kPa");
    expect(pRef.unit).toBe("kPa");
  });

  it("refuses what cannot be sent next to its field", () => {
    const values = withSoilEdit(defaultSoilValues(schemas), "/replicates", "two", schemas);
    const { errors } = buildSoilRequest(values, schemas);
    expect(errors.map((e) => e.pointer)).toContain("/replicates");
  });
});

// The form's fields against the server's: the page offers every field of the tests it runs
// (or says it leaves it to the server's default), has no field the server does not, and starts
// every field at the server's default.
import { describe, expect, it } from "vitest";
import { defaultFormValues, formValuesFromSpec } from "../../../src/pages/runs/runSpec.js";
import {
  GRADING_DIAMETER_POINTER,
  GRADING_PASSING_POINTER,
  fieldSchema,
  leafPointers,
  modesOf,
} from "../../../src/contract/labSpec.js";
import {
  LEFT_TO_THE_SERVER,
  SPEC_FIELDS,
  runFieldsFor,
} from "../../../src/pages/runs/runFields.js";

const pageTests = Object.keys(SPEC_FIELDS.find((field) => field.pointer === "/test").labels);
const offered = new Set([
  ...SPEC_FIELDS.map((field) => field.pointer),
  GRADING_DIAMETER_POINTER,
  GRADING_PASSING_POINTER,
]);
const variants = pageTests.flatMap((test) => modesOf(test).map((mode) => [test, mode]));

describe("the form's fields", () => {
  it("runs the tests the server runs, in each of their modes", () => {
    expect(pageTests.sort()).toEqual(["biaxial", "oedometer", "triaxial"]);
    expect(modesOf("oedometer")).toEqual(["plane_strain", "3d"]);
    expect(modesOf("triaxial")).toEqual(["3d"]);
  });

  it.each(variants)(
    "offer every field of a %s test in %s or leave it to the server",
    (test, mode) => {
      const missing = leafPointers(test, mode).filter(
        (pointer) => !offered.has(pointer) && !LEFT_TO_THE_SERVER.includes(pointer),
      );
      expect(missing).toEqual([]);
    },
  );

  it("are all fields the server has", () => {
    for (const field of SPEC_FIELDS) {
      const somewhere = variants.some(([test, mode]) => fieldSchema(field.pointer, test, mode));
      expect(somewhere, field.pointer).toBe(true);
    }
    for (const pointer of LEFT_TO_THE_SERVER)
      expect(
        variants.some(([test, mode]) => fieldSchema(pointer, test, mode)),
        pointer,
      ).toBe(true);
  });

  it.each(variants)("start at the server's defaults in a %s test in %s", (test, mode) => {
    const values =
      mode === modesOf(test)[0] ? defaultFormValues(test) : formValuesFromSpec({ test, mode });
    for (const field of runFieldsFor(test, mode)) {
      if (field.enabledBy || field.kind === "toggle") continue;
      if (field.pointer === "/test" || field.pointer === "/mode") continue;
      const expected = fieldSchema(field.pointer, test, mode).default;
      const text = values.fields[field.pointer];
      if (field.kind === "boolean") expect(text, field.pointer).toBe(expected);
      else if (expected === null) expect(text, field.pointer).toBe("");
      else if (Array.isArray(expected)) expect(text, field.pointer).toBe(expected.join(", "));
      else expect(text, field.pointer).toBe(String(expected));
    }
  });

  it("offer the server's choices, labelled", () => {
    const fields = runFieldsFor("biaxial", "plane_strain");
    const law = fields.find((field) => field.pointer === "/numerics/contact_law");
    expect(law.choices).toEqual([
      ["hertz_mindlin", "Hertz–Mindlin"],
      ["linear_spring_dashpot", "Linear spring–dashpot"],
    ]);
    expect(fieldSchema("/sample/porosity", "triaxial", "3d").maximum).toBe(0.48);
    expect(fieldSchema("/sample/relative_density", "triaxial", "3d").default).toBe(0.9);
    const test = fields.find((field) => field.pointer === "/test");
    expect(test.choices.map(([value]) => value)).toEqual(["biaxial", "triaxial", "oedometer"]);
  });

  it("show the declared unit as people write it, and a reading aid only where none is declared", () => {
    const fields = runFieldsFor("biaxial", "plane_strain");
    const unitOf = (pointer) => fields.find((field) => field.pointer === pointer).unit;
    expect(unitOf("/material/friction_deg")).toBe("°");
    expect(unitOf("/material/density_kg_m3")).toBe("kg/m³");
    expect(unitOf("/confining_kPa")).toBe("kPa");
    expect(unitOf("/walls/stiffness_factor")).toBe("× Eₚ");
  });
});

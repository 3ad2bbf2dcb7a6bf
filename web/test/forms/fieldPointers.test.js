import { describe, expect, it } from "vitest";
import { fieldForPointer, placeErrors } from "../../src/forms/fieldPointers.js";

const onScreen = new Set([
  "/test",
  "/material/E_MPa",
  "/confining_kPa",
  "/sample/grading/diameters_mm",
  "/sample/grading/diameters_mm/0",
  "/sample/grading/diameters_mm/1",
  "/numerics/time_step_safety",
]);

describe("an error's JSON pointer", () => {
  it("lands on the input of the same name", () => {
    expect(fieldForPointer("/material/E_MPa", onScreen)).toBe("/material/E_MPa");
    expect(fieldForPointer("/sample/grading/diameters_mm/1", onScreen)).toBe(
      "/sample/grading/diameters_mm/1",
    );
  });

  it("lands on the list's input for an element of a list", () => {
    expect(fieldForPointer("/confining_kPa/2", onScreen)).toBe("/confining_kPa");
    expect(fieldForPointer("/sample/grading/diameters_mm/7", onScreen)).toBe(
      "/sample/grading/diameters_mm",
    );
  });

  it("lands on the test selector for the mode when no mode selector is shown", () => {
    expect(fieldForPointer("/mode", onScreen)).toBe("/test");
    expect(fieldForPointer("/mode", new Set(["/test", "/mode"]))).toBe("/mode");
  });

  it("goes to the whole form when no input holds it", () => {
    expect(fieldForPointer("/numerics/max_steps_per_stage", onScreen)).toBeNull();
    expect(fieldForPointer("/", onScreen)).toBeNull();
    expect(fieldForPointer("", onScreen)).toBeNull();
    expect(fieldForPointer(undefined, onScreen)).toBeNull();
  });

  it("keeps what the field does not say: which list value, or which unknown field", () => {
    const { byField, general } = placeErrors(
      [
        {
          pointer: "/material/E_MPa",
          message: "/material/E_MPa: is -5, outside the allowed range (0, 1e+07] MPa",
        },
        { pointer: "/confining_kPa/1", message: "is -1, outside the allowed range (0, 1e+06] kPa" },
        { pointer: "/numerics/max_steps_per_stage", message: "is 1, outside [1000, 1e9]" },
        { pointer: "/", message: "a lab spec must be a JSON object" },
      ],
      onScreen,
    );
    expect(byField.get("/material/E_MPa")).toEqual([
      "is -5, outside the allowed range (0, 1e+07] MPa",
    ]);
    expect(byField.get("/confining_kPa")).toEqual([
      "value 2: is -1, outside the allowed range (0, 1e+06] kPa",
    ]);
    expect(general).toEqual([
      "/numerics/max_steps_per_stage: is 1, outside [1000, 1e9]",
      "a lab spec must be a JSON object",
    ]);
  });
});

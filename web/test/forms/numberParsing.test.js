import { describe, expect, it } from "vitest";
import { parseNumber, parseNumberList } from "../../src/forms/numberParsing.js";

describe("numbers as typed", () => {
  it("reads points, decimal commas and exponents, and refuses words", () => {
    expect(parseNumber("0.25")).toBe(0.25);
    expect(parseNumber(" 0,25 ")).toBe(0.25);
    expect(parseNumber("-5")).toBe(-5);
    expect(parseNumber("1e-3")).toBe(0.001);
    expect(parseNumber(".5")).toBe(0.5);
    expect(parseNumber("")).toBeNull();
    expect(parseNumber("12 kPa")).toBeNaN();
    expect(parseNumber("1,000.5")).toBeNaN();
  });

  it("reads lists split by commas, spaces or semicolons", () => {
    expect(parseNumberList("1, 2 4")).toEqual({ values: [1, 2, 4] });
    expect(parseNumberList("0,5; 1,5")).toEqual({ values: [0.5, 1.5] });
    expect(parseNumberList("")).toEqual({ values: [] });
    expect(parseNumberList("1, x, 3")).toEqual({ error: '"x" is not a number', index: 1 });
  });
});

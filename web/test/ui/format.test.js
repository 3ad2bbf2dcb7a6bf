import { describe, expect, it } from "vitest";
import { formatDuration, formatFixed, formatNumber, formatPercent } from "../../src/ui/format.js";

describe("numbers on the page", () => {
  it("keep significant digits, switch to exponents for the very small or large, dash the missing", () => {
    expect(formatNumber(98.2085, 3)).toBe("98.2");
    expect(formatNumber(1423.665, 4)).toBe("1424");
    expect(formatNumber(0.008178, 3)).toBe("0.00818");
    expect(formatNumber(8.85e-4, 2)).toBe("8.9e-4");
    expect(formatNumber(0)).toBe("0");
    expect(formatNumber(undefined)).toBe("—");
    expect(formatNumber(Number.NaN)).toBe("—");
    expect(formatFixed(29.70147, 1)).toBe("29.7");
    expect(formatPercent(0.0261219, 2)).toBe("2.61");
  });

  it("read durations as a person says them", () => {
    expect(formatDuration(3.62)).toBe("3.6 s");
    expect(formatDuration(125)).toBe("2 min 5 s");
    expect(formatDuration(7300)).toBe("2 h 1 min");
  });
});

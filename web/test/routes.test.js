import { describe, expect, it } from "vitest";
import { parseRoute, sectionOf } from "../src/routes.js";

describe("the page's addresses", () => {
  it("opens calibrate by default and each page by its URL", () => {
    expect(parseRoute("")).toEqual({ page: "calibrate" });
    expect(parseRoute("#/")).toEqual({ page: "calibrate" });
    expect(parseRoute("#/calibrations/12")).toEqual({ page: "calibration", id: 12 });
    expect(parseRoute("#/sweeps")).toEqual({ page: "sweeps" });
    expect(parseRoute("#/sweeps/3")).toEqual({ page: "sweep", id: 3 });
    expect(parseRoute("#/soil")).toEqual({ page: "soil" });
    expect(parseRoute("#/soil/4")).toEqual({ page: "soil-report", id: 4 });
    expect(parseRoute("#/runs")).toEqual({ page: "runs" });
    expect(parseRoute("#/runs/7")).toEqual({ page: "run", id: 7 });
    expect(parseRoute("#/history")).toEqual({ page: "history" });
  });

  it("takes an unknown address for the calibrate page", () => {
    expect(parseRoute("#/calibrations/x")).toEqual({ page: "calibrate" });
    expect(parseRoute("#/nowhere")).toEqual({ page: "calibrate" });
  });

  it("puts a page under its section", () => {
    expect(sectionOf("calibration")).toBe("calibrate");
    expect(sectionOf("sweep")).toBe("sweeps");
    expect(sectionOf("run")).toBe("runs");
    expect(sectionOf("soil-report")).toBe("soil");
    expect(sectionOf("history")).toBe("history");
  });
});

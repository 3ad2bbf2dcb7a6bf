import { describe, expect, it } from "vitest";
import { describeHealth } from "../../src/ui/health.js";

const healthy = {
  status: "ok",
  database: "ok",
  database_code: null,
  database_reason: null,
  unrecorded_runs: 0,
  queue_length: 2,
  running: 1,
  workers: 4,
  engine_version: "e1",
  interpretation_version: "i1",
};

describe("the health line", () => {
  it("is the plain summary while the store is sound", () => {
    const line = describeHealth(healthy);
    expect(line.status).toBe("ok");
    expect(line.text).toBe("engine e1 · 1 running · 2 queued · 4 workers · database ok");
  });

  it("says a full disk refuses new work and how many finished runs wait", () => {
    const line = describeHealth({
      ...healthy,
      status: "degraded",
      database: "full",
      database_code: 13,
      unrecorded_runs: 3,
    });
    expect(line.status).toBe("degraded");
    expect(line.text).toContain("disk is full");
    expect(line.text).toContain("3 finished runs wait to be recorded");
  });

  it("names each condition the server reports", () => {
    for (const database of ["busy", "read_only", "io_error", "corrupt"]) {
      const line = describeHealth({ ...healthy, status: "degraded", database });
      expect(line.text).toContain(" — ");
    }
  });
});

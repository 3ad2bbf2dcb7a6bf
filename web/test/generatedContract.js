// The contract as the server is to generate it (test/fixtures/openapi_generated.json): the
// CalibrationRequest, SweepRequest and CurveColumns declared from tables like LabSpec, every
// leaf with its type, unit, default and bounds, over the rest of today's document.
import { readFileSync } from "node:fs";
import { SCHEMAS } from "../src/contract/openapi.js";

const fixture = JSON.parse(
  readFileSync(new URL("./fixtures/openapi_generated.json", import.meta.url), "utf8"),
);

export const generatedSchemas = { ...SCHEMAS, ...fixture.components.schemas };

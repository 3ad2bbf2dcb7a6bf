// The OpenAPI document's LabSpec (made from the server's table of fields) judges lab specs as
// the server does: each recorded sample (tests/lab/lab_spec_samples.json, whose verdicts
// the server's own test checks) is valid for a standard JSON Schema validator exactly when the
// server accepts it, and a refused one is refused at the same field. Refusals that need several
// fields at once are the server's alone and are marked so.
import { readFileSync } from "node:fs";
import Ajv2020 from "ajv/dist/2020.js";
import { describe, expect, it } from "vitest";

const read = (path) => JSON.parse(readFileSync(new URL(path, import.meta.url), "utf8"));
const openapi = read("../../../contract/openapi.json");
const { samples } = read("../../../tests/lab/lab_spec_samples.json");

const ajv = new Ajv2020({ allErrors: true, strict: true, allowUnionTypes: true });
// The OpenAPI document's own keywords: components holds the schemas, x-unit is annotation.
ajv.addVocabulary(["x-unit", "components"]);
ajv.addSchema({ $id: "openapi", components: openapi.components }, "openapi");
const validate = ajv.getSchema("openapi#/components/schemas/LabSpec");

// The pointer each error is about: the instance's path, or the property missing or unknown.
function pointersOf(errors) {
  return errors.map((error) => {
    const property = error.params.missingProperty ?? error.params.additionalProperty;
    return property === undefined ? error.instancePath : `${error.instancePath}/${property}`;
  });
}

describe("LabSpec in the OpenAPI document", () => {
  it("is a valid JSON Schema with one variant per test and mode", () => {
    expect(validate).toBeTypeOf("function");
    expect(openapi.components.schemas.LabSpec.oneOf).toHaveLength(6);
  });

  for (const sample of samples) {
    const verdict = sample.refused_at === null ? "accepts" : `refuses ${sample.refused_at}`;
    it(`${verdict}: ${JSON.stringify(sample.spec)}`, () => {
      const valid = validate(sample.spec);
      if (sample.refused_at === null || sample.server_only) {
        expect(pointersOf(validate.errors ?? [])).toEqual([]);
        expect(valid).toBe(true);
      } else {
        expect(valid).toBe(false);
        expect(pointersOf(validate.errors)).toContain(sample.refused_at);
      }
    });
  }
});

// The fields of the requests the page sends beside a lab spec: CalibrationRequest, SweepRequest
// and SoilReportRequest. Their lab-spec parts (sample, grains) are a lab spec's, so a field the
// request does not declare itself is read from the LabSpec of the request's test.

import { fieldSchema as labFieldSchema, modesOf } from "./labSpec.js";
import { SCHEMAS, schemaAt } from "./openapi.js";

/**
 * A request field's schema, or null where neither the request nor the test's lab spec has it.
 * @param {string} name "CalibrationRequest" | "SweepRequest" | "SoilReportRequest"
 * @param {object} selection {pointer: value} of the constants that pick variants ("/test",
 *   "/design/kind")
 */
export function requestFieldSchema(name, pointer, selection = {}, schemas = SCHEMAS) {
  const own = schemaAt(schemas[name], pointer, selection, schemas);
  if (own && !(own.type === "object" && !own.properties)) return own;
  const test = selection["/test"] ?? schemaAt(schemas[name], "/test", {}, schemas)?.default;
  if (!test) return null;
  return labFieldSchema(pointer, test, modesOf(test, schemas)[0], schemas);
}

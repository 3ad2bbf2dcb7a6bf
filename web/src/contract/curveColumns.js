// The columns of a result's curves as the server declares them (CurveColumns["x-columns"]), the
// same the C++ CSV writer writes, so a CSV from the page and one from `graincal run` agree.

import { SCHEMAS } from "./openapi.js";

/** The declared columns of a test's curves ("shear" or "oedometer"), or null if undeclared. */
export function curveColumns(kind, schemas = SCHEMAS) {
  const columns = schemas.CurveColumns?.["x-columns"]?.[kind];
  return Array.isArray(columns) ? columns : null;
}

// The contract the page is built with: contract/openapi.json, generated from the server's
// tables (a test on the C++ side checks it equals what they make), so the page's tests read the
// same document the page does.
import { SCHEMAS } from "../src/contract/openapi.js";

export const generatedSchemas = SCHEMAS;

// A form's fields: a page's presentation entries (label, group, order, hint, the labels of the
// choices) joined with what the contract declares of each field (its type, default, choices,
// unit, whether it takes null). A page never writes a default, a bound or a unit here; it says
// how a field reads, and the contract says what it is.

import { fieldFacts, unitText } from "../contract/openapi.js";

function kindOf(entry, facts) {
  if (entry.kind) return entry.kind; // "toggle", "pair": how the page reads a declared field
  if (facts.enum) return "choice";
  if (facts.boolean) return "boolean";
  if (facts.list) return facts.pair ? "pair" : "numberList";
  if (facts.integer) return "integer";
  return "number";
}

/**
 * @param {object[]} entries presentation entries: {pointer, key?, group?, label, hint?,
 *   labels?: {choice: label}, unitNote?: a reading aid for a field the contract gives no unit,
 *   kind?: "toggle" | "pair", enabledBy?, suggested?: what a required field without a default
 *   starts with once its toggle is on}
 * @param {(pointer: string) => object|null} schemaOf the field's schema now, null where the
 *   request in its present shape (test, mode, design) has no such field
 * @returns {object[]} the fields that apply, in the entries' order
 */
export function resolveFields(entries, schemaOf) {
  const fields = [];
  for (const entry of entries) {
    const schema = schemaOf(entry.pointer);
    if (!schema) continue;
    const facts = fieldFacts(schema);
    const kind = kindOf(entry, facts);
    fields.push({
      ...entry,
      key: entry.key ?? entry.pointer,
      kind,
      facts,
      nullable: facts.nullable,
      optional: facts.nullable || facts.default === undefined,
      unit: unitText(facts.unit) ?? entry.unitNote ?? null,
      choices: (facts.enum ?? []).map((value) => [value, entry.labels?.[value] ?? value]),
      start:
        kind === "toggle" ? false : (entry.suggested ?? facts.example ?? facts.default ?? null),
    });
  }
  return fields;
}

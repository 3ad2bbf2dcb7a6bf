// Where a refused field's message goes. The server names the field by JSON pointer; the form's
// inputs carry those pointers as names. A pointer into a list ("/confining_kPa/2") lands on the
// list's input, one inside a grading cell on that cell, and one the form has no input for
// (say "/numerics/max_steps_per_stage") on the nearest enclosing field, or on the form itself.

// The mode follows from the test kind except for the oedometer, so with no mode selector on
// screen a complaint about the mode is one about the test.
const ALIASES = { "/mode": "/test" };

/**
 * @param {string} pointer the server's (or the spec builder's) JSON pointer
 * @param {Set<string>} fieldNames the names of the inputs on screen now
 * @returns {string|null} the input to mark, or null for a message about the whole form
 */
export function fieldForPointer(pointer, fieldNames) {
  if (typeof pointer !== "string" || !pointer.startsWith("/")) return null;
  let candidate = pointer;
  while (candidate !== "") {
    if (fieldNames.has(candidate)) return candidate;
    const alias = ALIASES[candidate];
    if (alias && fieldNames.has(alias)) return alias;
    candidate = candidate.slice(0, candidate.lastIndexOf("/"));
  }
  return null;
}

/**
 * Groups errors by the input they belong to: {byField: Map(name → [message]), general: [message]}.
 * A message that lands on an enclosing field keeps the part of the pointer it lost, so
 * "/confining_kPa/2" reads "value 3: …".
 */
export function placeErrors(errors, fieldNames) {
  const byField = new Map();
  const general = [];
  for (const { pointer, message: fullMessage } of errors) {
    // The server starts its message with the pointer; next to the field that is noise.
    const message =
      pointer && fullMessage.startsWith(`${pointer}: `)
        ? fullMessage.slice(pointer.length + 2)
        : fullMessage;
    const field = fieldForPointer(pointer, fieldNames);
    if (field === null) {
      general.push(pointer && pointer !== "/" ? `${pointer}: ${message}` : message);
      continue;
    }
    const rest = pointer.slice(field.length);
    const listIndex = /^\/(\d+)$/.exec(rest);
    let text = message;
    if (listIndex) text = `value ${Number(listIndex[1]) + 1}: ${message}`;
    else if (rest) text = `${rest.slice(1)}: ${message}`;
    if (!byField.has(field)) byField.set(field, []);
    byField.get(field).push(text);
  }
  return { byField, general };
}

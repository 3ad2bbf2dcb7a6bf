// Reading numbers as an engineer types them: "0.25", "0,25" (decimal comma), "1e-3", and lists
// separated by commas, semicolons or spaces ("1, 5, 10" or "1; 2,5; 4"). Inputs are text rather
// than type=number so that the page, not the browser's locale, decides what a number is.

/** A number, null for a blank entry, NaN for anything that is not a number. */
export function parseNumber(text) {
  const trimmed = String(text ?? "").trim();
  if (trimmed === "") return null;
  const normalised = trimmed.includes(".") ? trimmed : trimmed.replace(",", ".");
  if (!/^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(normalised)) return NaN;
  return Number(normalised);
}

/**
 * A list of numbers. With a semicolon anywhere, semicolons and spaces separate and commas are
 * decimal commas; otherwise commas and spaces separate. Returns {values} or {error, index}.
 */
export function parseNumberList(text) {
  const trimmed = String(text ?? "").trim();
  if (trimmed === "") return { values: [] };
  const items = trimmed.includes(";") ? trimmed.split(/[\s;]+/) : trimmed.split(/[\s,]+/);
  const values = [];
  for (const [index, item] of items.filter((part) => part !== "").entries()) {
    const value = parseNumber(item);
    if (!Number.isFinite(value)) return { error: `"${item}" is not a number`, index };
    values.push(value);
  }
  return { values };
}

/** How a list is shown in its input. */
export function formatNumberList(values) {
  return values.map(String).join(", ");
}

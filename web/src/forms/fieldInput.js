// One labelled input of the run form. Its name is the field's JSON pointer in the spec, and its
// error slot says so too (data-error-for), which is how a server's complaint finds it.

import { h } from "../ui/dom.js";

const LIST_KINDS = ["numberList", "list", "pair"];

export const inputId = (pointer) => `field${pointer.replace(/[^A-Za-z0-9]/g, "_")}`;

/** The slot where the messages about a field appear. */
export function errorSlot(pointer) {
  return h("span", {
    class: "field-error",
    id: `${inputId(pointer)}-error`,
    dataset: { errorFor: pointer },
    role: "alert",
  });
}

function control(field, value, onChange, disabled, choices) {
  const common = {
    id: inputId(field.pointer),
    name: field.pointer,
    disabled,
    "aria-describedby": `${inputId(field.pointer)}-error`,
  };
  if (field.kind === "choice") {
    return h(
      "select",
      { ...common, onChange: (event) => onChange(event.target.value) },
      choices.map(([option, label]) =>
        h("option", { value: option, selected: option === value, text: label }),
      ),
    );
  }
  if (field.kind === "boolean" || field.kind === "toggle") {
    return h("input", {
      ...common,
      type: "checkbox",
      checked: value,
      onChange: (event) => onChange(event.target.checked),
    });
  }
  // Lists (and [lower, upper] pairs) need the comma and semicolon a decimal keyboard may lack.
  const list = LIST_KINDS.includes(field.kind);
  return h("input", {
    ...common,
    type: "text",
    inputmode: list ? "text" : "decimal",
    autocomplete: "off",
    spellcheck: "false",
    value,
    class: field.kind === "numberList" ? "wide" : null,
    onInput: (event) => onChange(event.target.value),
  });
}

/**
 * @param {object} field an entry of SPEC_FIELDS
 * @param {string|boolean} value what the form holds for it
 * @param {(value: string|boolean) => void} onChange
 * @param {{disabled?: boolean, choices?: string[][]}} options choices: [value, label] of a choice
 */
export function fieldInput(field, value, onChange, { disabled = false, choices = [] } = {}) {
  const isCheckbox = field.kind === "boolean" || field.kind === "toggle";
  const label = h(
    "label",
    { for: inputId(field.pointer) },
    field.label,
    field.unit ? h("span", { class: "unit", text: ` (${field.unit})` }) : null,
  );
  return h(
    "div",
    {
      class: `field${isCheckbox ? " checkbox" : ""}${field.kind === "numberList" ? " span-all" : ""}`,
      dataset: { field: field.pointer },
    },
    isCheckbox
      ? [control(field, value, onChange, disabled, choices), label]
      : [label, control(field, value, onChange, disabled, choices)],
    field.hint ? h("small", { class: "hint", text: field.hint }) : null,
    errorSlot(field.pointer),
  );
}

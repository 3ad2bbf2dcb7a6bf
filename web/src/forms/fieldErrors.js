// Shows the messages about refused fields next to those fields, and the rest above the form.

import { placeErrors } from "./fieldPointers.js";

function slotsOf(form) {
  const slots = new Map();
  for (const slot of form.querySelectorAll("[data-error-for]"))
    slots.set(slot.dataset.errorFor, slot);
  return slots;
}

export function clearFieldErrors(form, banner) {
  for (const slot of form.querySelectorAll("[data-error-for]")) slot.textContent = "";
  for (const input of form.querySelectorAll("[aria-invalid]"))
    input.removeAttribute("aria-invalid");
  banner.replaceChildren();
  banner.hidden = true;
}

/** Clears the message of one field once the user edits it. */
export function clearFieldError(form, pointer) {
  const slot = slotsOf(form).get(pointer);
  if (slot) slot.textContent = "";
  form.querySelector(`[name="${CSS.escape(pointer)}"]`)?.removeAttribute("aria-invalid");
}

/**
 * @param {HTMLFormElement} form
 * @param {HTMLElement} banner where messages that name no field on screen go
 * @param {{pointer: string, message: string}[]} errors
 */
export function showFieldErrors(form, banner, errors) {
  clearFieldErrors(form, banner);
  const slots = slotsOf(form);
  const { byField, general } = placeErrors(errors, new Set(slots.keys()));
  let first = null;
  for (const [pointer, messages] of byField) {
    const slot = slots.get(pointer);
    slot.textContent = messages.join("; ");
    const details = slot.closest("details");
    if (details) details.open = true;
    const input = form.querySelector(`[name="${CSS.escape(pointer)}"]`);
    input?.setAttribute("aria-invalid", "true");
    first ??= input ?? slot;
  }
  if (general.length > 0) {
    banner.append(
      ...general.map((message) =>
        Object.assign(document.createElement("p"), { textContent: message }),
      ),
    );
    banner.hidden = false;
    first = banner;
  }
  first?.scrollIntoView?.({ block: "center", behavior: "smooth" });
  if (first && "focus" in first && first !== banner) first.focus({ preventScroll: true });
}

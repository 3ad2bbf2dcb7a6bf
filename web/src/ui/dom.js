// ui/ owns the page's small building blocks: h() (this module), formatting, downloads, the
// status badge, the Poller and the shape of a polled page. It may import api/ (isActive);
// nothing above it.
//
// A few lines instead of a framework: h("tag", props, ...children) builds an element.
// props: class, text, dataset, on<Event> handlers, anything else becomes an attribute
// (false/null/undefined leave it off). Children may be nodes, strings, arrays or null.

export function h(tag, props = {}, ...children) {
  const element = document.createElement(tag);
  for (const [key, value] of Object.entries(props ?? {})) {
    if (value === false || value === null || value === undefined) continue;
    if (key === "class") element.className = value;
    else if (key === "text") element.textContent = value;
    else if (key === "dataset") Object.assign(element.dataset, value);
    else if (key.startsWith("on") && typeof value === "function")
      element.addEventListener(key.slice(2).toLowerCase(), value);
    else if (key === "value") element.value = value;
    else if (key === "checked") element.checked = Boolean(value);
    else element.setAttribute(key, value === true ? "" : String(value));
  }
  append(element, children);
  return element;
}

function append(element, children) {
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    if (Array.isArray(child)) append(element, child);
    else element.append(child instanceof Node ? child : String(child));
  }
}

/** Replaces an element's children, with the same leniency as h() (null children are left out). */
export function replaceContent(element, ...children) {
  element.replaceChildren();
  append(element, children);
  return element;
}

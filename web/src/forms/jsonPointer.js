// JSON pointers (RFC 6901), the way the server names the field at fault in a spec.

export function pointerSegments(pointer) {
  if (!pointer || pointer === "/") return [];
  return pointer
    .replace(/^\//, "")
    .split("/")
    .map((segment) => segment.replace(/~1/g, "/").replace(/~0/g, "~"));
}

/** The value at a pointer, or undefined when any step is missing. */
export function valueAt(document, pointer) {
  let node = document;
  for (const segment of pointerSegments(pointer)) {
    if (node === null || typeof node !== "object") return undefined;
    node = node[segment];
  }
  return node;
}

/** Sets the value at a pointer, creating the objects on the way. */
export function setAt(document, pointer, value) {
  const segments = pointerSegments(pointer);
  let node = document;
  for (const segment of segments.slice(0, -1)) {
    if (node[segment] === null || typeof node[segment] !== "object") node[segment] = {};
    node = node[segment];
  }
  node[segments[segments.length - 1]] = value;
}

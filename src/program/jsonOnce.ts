// The JSON text of an object that never changes once made (a program state, a compiled part),
// written once: an edit of a large program replaces a few such objects and keeps the rest, so the
// texts sent or saved after it reuse the others'.
const texts = new WeakMap<object, string>();

/** `JSON.stringify(o)`, made the first time it is asked for `o`. */
export function jsonOnce(o: object): string {
  let text = texts.get(o);
  if (text === undefined) texts.set(o, (text = JSON.stringify(o)));
  return text;
}

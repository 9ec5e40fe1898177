// Keeps a canvas item object from one render to the next while what it is made from is unchanged.
// React Flow compares the node and edge objects it is given by identity: an edit of a large program
// that made new objects for every state and transition re-rendered all of them (and every
// transition re-routed); with the objects kept, an edit re-renders what it touched.

export type ItemMemo<K extends object, T> = WeakMap<K, { parts: readonly unknown[]; item: T }>;

/**
 * The item last made from `key` (a state or transition of the program) when the other `parts` it
 * is made from were the same values (by identity, in order); else `make()`, remembered.
 */
export function stableItem<K extends object, T>(memo: ItemMemo<K, T>, key: K, parts: readonly unknown[], make: () => T): T {
  const last = memo.get(key);
  if (last && last.parts.length === parts.length && last.parts.every((p, i) => Object.is(p, parts[i]))) return last.item;
  const item = make();
  memo.set(key, { parts, item });
  return item;
}

/**
 * `next`, or the array last made from `key` when it holds the same items in the same order: React
 * Flow replaces its whole node or edge table (and notifies every node and edge) when it is given a
 * new array, so an edit that changed only the states keeps the transitions' array.
 */
export function stableArray<K extends object, T>(memo: WeakMap<K, T[]>, key: K, next: T[]): T[] {
  const last = memo.get(key);
  if (last && last.length === next.length && last.every((item, i) => item === next[i])) return last;
  memo.set(key, next);
  return next;
}

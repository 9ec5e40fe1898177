// Keeps a canvas item object from one render to the next while what it is made from is unchanged.
// React Flow compares the node objects it is given by identity: an edit of a large program that
// made new objects for every state re-rendered all of them; with the objects kept, an edit
// re-renders what it touched.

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

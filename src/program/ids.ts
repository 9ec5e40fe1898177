// Ids for states, items and transitions: short, random, unique within a program.
export function newId(prefix: 'state' | 'prop' | 'group' | 'tr'): string {
  const bytes = crypto.getRandomValues(new Uint8Array(6));
  return `${prefix}-${Array.from(bytes, (b) => b.toString(36).padStart(2, '0')).join('')}`;
}

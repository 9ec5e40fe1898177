// Seeded generators of hostile JS input for the fuzz targets: a mutated copy of a valid value,
// with getters and Proxy traps that throw, cycles, deep nesting, BigInts, functions, non-finite and
// huge numbers, wrong types and lengths, unknown names, typed arrays and long strings.

/** SplitMix32-style seeded generator: same seed, same cases. */
export class Rng {
  private s: number;
  constructor(seed: number) {
    this.s = seed >>> 0;
  }
  next(): number {
    this.s = (this.s + 0x9e3779b9) >>> 0;
    let z = this.s;
    z = Math.imul(z ^ (z >>> 16), 0x85ebca6b) >>> 0;
    z = Math.imul(z ^ (z >>> 13), 0xc2b2ae35) >>> 0;
    return ((z ^ (z >>> 16)) >>> 0) / 4294967296;
  }
  int(n: number): number {
    return Math.floor(this.next() * n);
  }
  pick<T>(items: readonly T[]): T {
    return items[this.int(items.length)];
  }
}

const BAD_NUMBERS = [NaN, Infinity, -Infinity, 1e308, -1e308, 1e200, 1e-320, -0, 0, 7, 1e9, -1, 2 ** 53 + 1];

function deep(depth: number, leaf: unknown): unknown {
  let v = leaf;
  for (let i = 0; i < depth; i++) v = [v];
  return v;
}

/** A hostile replacement for one value. */
export function hostile(rng: Rng, original: unknown): unknown {
  switch (rng.int(16)) {
    case 0:
      return rng.pick(BAD_NUMBERS);
    case 1:
      return {
        get value() {
          throw new Error('boom');
        },
      };
    case 2:
      return new Proxy(
        {},
        {
          ownKeys() {
            throw new Error('trap');
          },
        },
      );
    case 3: {
      const g: Record<string, unknown> = { type: 'Translation', value: [0, 0, 0] };
      g.self = g;
      return g;
    }
    case 4:
      return deep(rng.pick([40, 3000, 100000]), 1);
    case 5:
      return BigInt(7);
    case 6:
      return () => 1;
    case 7:
      return Symbol('s');
    case 8:
      return 'x'.repeat(rng.pick([0, 1, 300, 100000]));
    case 9:
      return Array.isArray(original) ? [...original, 0] : [original];
    case 10:
      return Array.isArray(original) ? original.slice(1) : null;
    case 11:
      return new Float64Array([1, 2, 3]);
    case 12:
      return undefined;
    case 13:
      return { __proto__: null, type: 'Rotation', value: [rng.pick(BAD_NUMBERS), 0, 0, 1] };
    case 14:
      return 'unknown_' + rng.int(100);
    default:
      return typeof original === 'number' ? original * rng.pick([1e6, -1, 1e300]) : {};
  }
}

/** Replaces one value at a random path (or deletes it, or adds an extra key beside it). */
function edit(rng: Rng, root: unknown): unknown {
  let parent: Record<string, unknown> | null = null;
  let key = '';
  let node: unknown = root;
  while (node !== null && typeof node === 'object' && rng.next() < 0.7) {
    const keys = Object.keys(node);
    if (keys.length === 0) break;
    parent = node as Record<string, unknown>;
    key = rng.pick(keys);
    node = parent[key];
  }
  if (parent === null) return hostile(rng, node);
  if (rng.next() < 0.1) delete parent[key];
  else parent[key] = hostile(rng, node);
  if (rng.next() < 0.2) parent['extra' + rng.int(5)] = hostile(rng, null);
  return root;
}

/** A deep copy of `value` with 1–3 of its values (at any depth) replaced by hostile ones. */
export function mutate(rng: Rng, value: unknown): unknown {
  const copy = structuredClone(value) as unknown;
  const edits = 1 + rng.int(3);
  let result = copy;
  for (let e = 0; e < edits; e++) {
    try {
      result = edit(rng, result);
    } catch {
      // The walk reached a hostile value of an earlier edit (a throwing Proxy, a typed array): keep it.
    }
  }
  return result;
}

/** URDF text with 1–3 edits: bad values, cut or copied pieces, deep nesting. */
export function mutateText(rng: Rng, text: string): string {
  const pieces = [
    '1e308',
    '-1e309',
    'nan',
    '',
    '1 2',
    'abc',
    '<',
    '>',
    '"',
    '<joint>',
    '</link>',
    '<limit/>',
    'type="spinny"',
    '<mimic joint="j1" multiplier="1e200"/>',
    '<!--',
    '&amp;',
    '<link name="l1"/>',
    '<a>'.repeat(3000),
  ];
  let t = text;
  for (let e = 1 + rng.int(3); e > 0; e--) {
    const i = rng.int(t.length + 1);
    const j = Math.min(t.length, i + rng.int(40));
    const op = rng.int(4);
    const piece = rng.pick(pieces);
    t =
      op === 0
        ? t.slice(0, i) + piece + t.slice(j)
        : op === 1
          ? t.slice(0, i) + t.slice(j)
          : op === 2
            ? t.slice(0, j) + t.slice(i, j) + t.slice(j)
            : t.slice(0, i) + piece + t.slice(i);
  }
  return t;
}

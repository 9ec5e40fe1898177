// The compiled program as the `loadProgram` message carries it (protocol 5): each objective, state
// and transition as JSON text, sent to a worker once. Compiling keeps the objects of the states an
// edit did not touch, and a compiled part never changes, so the page numbers each part object; a
// load sends the texts of the parts that worker has not had and the numbers of all of them, and the
// worker puts the program's JSON text back together. After an edit of a 2 000-property program a
// load carries that edit's parts (a few KB), not the whole program (550 KB to build and clone).
import { jsonOnce } from '../program/jsonOnce';
import type { CompiledProgram } from '../program/types';

export type ProgramParts = {
  /** The texts of parts new to the worker, by number. */
  texts: [number, string][];
  objectives: number[];
  states: [id: string, part: number][];
  transitions: number[];
  /** The program's other fields, as one JSON object's text. */
  rest: string;
};

const numbers = new WeakMap<object, number>();
let lastNumber = 0;
function numberOf(part: object): number {
  let n = numbers.get(part);
  if (n === undefined) numbers.set(part, (n = ++lastNumber));
  return n;
}

/** The page's end, for one worker: which parts that worker holds (those of the last load). */
export class ProgramPartsWriter {
  private held = new Set<number>();

  write(program: CompiledProgram): ProgramParts {
    const { objectives, states, transitions, ...rest } = program;
    const texts: [number, string][] = [];
    const named = new Set<number>();
    const part = (o: object) => {
      const n = numberOf(o);
      if (!this.held.has(n) && !named.has(n)) texts.push([n, jsonOnce(o)]);
      named.add(n);
      return n;
    };
    const parts = {
      texts,
      objectives: objectives.map(part),
      states: Object.entries(states).map(([id, s]): [string, number] => [id, part(s)]),
      transitions: transitions.map(part),
      rest: JSON.stringify(rest),
    };
    this.held = named; // the reader keeps exactly the parts a load names
    return parts;
  }
}

/** The worker's end: the texts of the parts the last load named. */
export class ProgramPartsReader {
  private texts = new Map<number, string>();

  /** The program's JSON text (`JSON.stringify` of it, keys in another order). */
  read(p: ProgramParts): string {
    for (const [n, text] of p.texts) this.texts.set(n, text);
    const text = (n: number) => {
      const t = this.texts.get(n);
      if (t === undefined) throw new Error(`the compiled program names part ${n}, which was never sent`);
      return t;
    };
    const rest = p.rest.length > 2 ? `,${p.rest.slice(1, -1)}` : '';
    const json = `{"objectives":[${p.objectives.map(text).join(',')}],"states":{${p.states
      .map(([id, n]) => `${JSON.stringify(id)}:${text(n)}`)
      .join(',')}},"transitions":[${p.transitions.map(text).join(',')}]${rest}}`;
    const named = new Set([...p.objectives, ...p.states.map(([, n]) => n), ...p.transitions]);
    for (const n of this.texts.keys()) if (!named.has(n)) this.texts.delete(n);
    return json;
  }
}

/** Every part of `program`: a load for a worker holding none. */
export const allParts = (program: CompiledProgram): ProgramParts => new ProgramPartsWriter().write(program);

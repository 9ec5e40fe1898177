// Pure edits of a program's states: each takes a Program and returns a new one, or a refusal that
// says why (shown to the user; the program is unchanged).
import { newId } from './ids';
import type { Program, ProgramState, StateItem, StateKind } from './types';

export type Refusal = { refused: string };
export type EditResult = Program | Refusal;

export const isRefusal = (r: EditResult | unknown): r is Refusal => typeof r === 'object' && r !== null && 'refused' in r;

export const KIND_LABEL: Record<StateKind, string> = { powerOn: 'Power On', state: 'State', powerOff: 'Power Off' };

export function findState(program: Program, id: string): ProgramState | undefined {
  return program.states.find((s) => s.id === id);
}

function mapState(program: Program, id: string, fn: (s: ProgramState) => ProgramState): Program {
  return { ...program, states: program.states.map((s) => (s.id === id ? fn(s) : s)) };
}

function uniqueName(program: Program, base: string): string {
  const names = new Set(program.states.map((s) => s.name));
  if (!names.has(base)) return base;
  for (let i = 2; ; i++) if (!names.has(`${base} ${i}`)) return `${base} ${i}`;
}

/** Adds a state (Power On and Power Off at most once each). Returns the program and the new id. */
export function addState(program: Program, kind: StateKind, position: { x: number; y: number }, name?: string): { program: Program; id: string } | Refusal {
  if (kind !== 'state' && program.states.some((s) => s.kind === kind))
    return { refused: `The program already has a ${KIND_LABEL[kind]} state; there is only one.` };
  const id = newId('state');
  const state: ProgramState = { id, name: uniqueName(program, name ?? (kind === 'state' ? 'State' : KIND_LABEL[kind])), kind, position, items: [] };
  return { program: { ...program, states: [...program.states, state] }, id };
}

export function renameState(program: Program, id: string, name: string): EditResult {
  const trimmed = name.trim();
  if (!trimmed) return { refused: 'A state needs a name.' };
  return mapState(program, id, (s) => ({ ...s, name: trimmed }));
}

export function moveState(program: Program, id: string, position: { x: number; y: number }): EditResult {
  if (!Number.isFinite(position.x) || !Number.isFinite(position.y)) return { refused: 'A state position must be a finite number.' };
  return mapState(program, id, (s) => ({ ...s, position: { x: Math.round(position.x), y: Math.round(position.y) } }));
}

export function setCollapsed(program: Program, id: string, collapsed: boolean): EditResult {
  return mapState(program, id, (s) => ({ ...s, collapsed }));
}

/** Deletes states and every transition touching them; Power On stays (a program needs one). */
export function deleteStates(program: Program, ids: string[]): EditResult {
  if (ids.some((id) => findState(program, id)?.kind === 'powerOn')) return { refused: 'Power On cannot be deleted: every program starts there.' };
  const gone = new Set(ids);
  return {
    ...program,
    states: program.states.filter((s) => !gone.has(s.id)),
    transitions: program.transitions.filter((t) => !gone.has(t.from) && !gone.has(t.to)),
  };
}

/** A deep copy of items with fresh ids (so property ids stay unique across the program). */
export function cloneItems(items: StateItem[]): StateItem[] {
  return items.map((item) =>
    item.type === 'property'
      ? { ...structuredClone(item), id: newId('prop') }
      : { ...structuredClone(item), id: newId('group'), items: item.items.map((c) => ({ ...structuredClone(c), id: newId('prop') })) },
  );
}

/**
 * Inserts copies of `states` (from this or another program) offset by `offset`, with fresh ids;
 * transitions between the copied states are copied too. Power On/Off copies become plain states
 * when the program already has one. Returns the new state ids.
 */
export function pasteStates(
  program: Program,
  states: ProgramState[],
  transitions: Program['transitions'],
  offset = { x: 40, y: 40 },
): { program: Program; ids: string[] } {
  let next = program;
  const idMap = new Map<string, string>();
  for (const s of states) {
    const kind: StateKind = s.kind !== 'state' && next.states.some((x) => x.kind === s.kind) ? 'state' : s.kind;
    const id = newId('state');
    idMap.set(s.id, id);
    const name = uniqueName(next, kind === s.kind && kind !== 'state' ? s.name : `${s.name} copy`);
    const copy: ProgramState = {
      ...s,
      id,
      kind,
      name,
      position: { x: s.position.x + offset.x, y: s.position.y + offset.y },
      items: kind === 'state' ? cloneItems(s.items) : [],
    };
    next = { ...next, states: [...next.states, copy] };
  }
  const copied = transitions
    .filter((t) => idMap.has(t.from) && idMap.has(t.to))
    .map((t) => ({ ...structuredClone(t), id: newId('tr'), from: idMap.get(t.from)!, to: idMap.get(t.to)! }));
  return { program: { ...next, transitions: [...next.transitions, ...copied] }, ids: [...idMap.values()] };
}

export function duplicateStates(program: Program, ids: string[]): { program: Program; ids: string[] } {
  const states = program.states.filter((s) => ids.includes(s.id));
  return pasteStates(program, states, program.transitions);
}

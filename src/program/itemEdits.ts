// Pure edits of the properties and groups inside states.
import type { ObjectiveKindName } from '../solver/types';
import { BEHAVIORS, newBehavior, type RobotNames } from './behaviors';
import { newId } from './ids';
import type { EditResult, Refusal } from './stateEdits';
import type { GroupItem, Program, ProgramState, PropertyItem, StateItem } from './types';

export type ItemLocation = { state: ProgramState; group: GroupItem | null; item: StateItem; index: number };

export function findItem(program: Program, itemId: string): ItemLocation | undefined {
  for (const state of program.states)
    for (const [index, item] of state.items.entries()) {
      if (item.id === itemId) return { state, group: null, item, index };
      if (item.type === 'group') {
        const j = item.items.findIndex((c) => c.id === itemId);
        if (j >= 0) return { state, group: item, item: item.items[j], index: j };
      }
    }
  return undefined;
}

/** Where an item goes: a state's top level (groupId null) or a group, at `index` (end when absent). */
export type Place = { stateId: string; groupId: string | null; index?: number };

function insertAt<T>(list: T[], item: T, index?: number): T[] {
  const at = index === undefined ? list.length : Math.max(0, Math.min(index, list.length));
  return [...list.slice(0, at), item, ...list.slice(at)];
}

function withoutItem(program: Program, itemId: string): Program {
  return {
    ...program,
    states: program.states.map((s) => ({
      ...s,
      items: s.items.filter((i) => i.id !== itemId).map((i) => (i.type === 'group' ? { ...i, items: i.items.filter((c) => c.id !== itemId) } : i)),
    })),
  };
}

function insertItem(program: Program, item: StateItem, place: Place): EditResult {
  const state = program.states.find((s) => s.id === place.stateId);
  if (!state) return { refused: 'That state no longer exists.' };
  if (state.kind !== 'state') return { refused: `${state.name} holds no properties: add them to a state.` };
  if (place.groupId === null) return mapItems(program, state.id, (items) => insertAt(items, item, place.index));
  if (item.type === 'group') return { refused: 'Groups do not nest: drop the group beside the other one.' };
  const group = state.items.find((i) => i.id === place.groupId);
  if (!group || group.type !== 'group') return { refused: 'That group no longer exists.' };
  return mapItems(program, state.id, (items) =>
    items.map((i) => (i.id === group.id && i.type === 'group' ? { ...i, items: insertAt(i.items, item, place.index) } : i)),
  );
}

function mapItems(program: Program, stateId: string, fn: (items: StateItem[]) => StateItem[]): Program {
  return { ...program, states: program.states.map((s) => (s.id === stateId ? { ...s, items: fn(s.items) } : s)) };
}

/** Adds a Behavior Property with robot-filled parameters and a default goal. Returns its id. */
export function addProperty(program: Program, kind: ObjectiveKindName, place: Place, names?: RobotNames): { program: Program; id: string } | Refusal {
  const { behavior, goal } = newBehavior(kind, names);
  const property: PropertyItem = { type: 'property', id: newId('prop'), name: BEHAVIORS[kind].label, behavior, ...(goal ? { goal } : {}) };
  const next = insertItem(program, property, place);
  return 'refused' in next ? next : { program: next, id: property.id };
}

export function addGroup(program: Program, place: Place): { program: Program; id: string } | Refusal {
  const group: GroupItem = { type: 'group', id: newId('group'), name: 'Group', priority: 'standard', items: [] };
  const next = insertItem(program, group, { ...place, groupId: null });
  return 'refused' in next ? next : { program: next, id: group.id };
}

/** Moves an item to a new place (another position, into or out of a group, another state). */
export function moveItem(program: Program, itemId: string, place: Place): EditResult {
  const found = findItem(program, itemId);
  if (!found) return { refused: 'That property no longer exists.' };
  return insertItem(withoutItem(program, itemId), found.item, place);
}

/** Moves an item one step up or down within its list (keyboard reordering). */
export function nudgeItem(program: Program, itemId: string, delta: -1 | 1): EditResult {
  const found = findItem(program, itemId);
  if (!found) return { refused: 'That property no longer exists.' };
  const length = found.group ? found.group.items.length : found.state.items.length;
  const index = found.index + delta;
  if (index < 0 || index >= length) return program;
  return moveItem(program, itemId, { stateId: found.state.id, groupId: found.group?.id ?? null, index });
}

export function removeItem(program: Program, itemId: string): EditResult {
  return findItem(program, itemId) ? withoutItem(program, itemId) : { refused: 'That property no longer exists.' };
}

type PropertyPatch = Partial<Pick<PropertyItem, 'name' | 'behavior' | 'goal' | 'weightOverride' | 'muted'>>;
type GroupPatch = Partial<Pick<GroupItem, 'name' | 'priority' | 'muted'>>;

export function updateItem(program: Program, itemId: string, patch: PropertyPatch | GroupPatch): EditResult {
  const found = findItem(program, itemId);
  if (!found) return { refused: 'That property no longer exists.' };
  const patched = { ...found.item, ...patch } as StateItem;
  if (patched.type === 'property' && patched.behavior.kind !== (found.item as PropertyItem).behavior.kind) return { refused: 'A property keeps its kind.' };
  return mapItems(program, found.state.id, (items) =>
    items.map((i) =>
      i.id === itemId ? patched : i.type === 'group' ? { ...i, items: i.items.map((c) => (c.id === itemId ? (patched as PropertyItem) : c)) } : i,
    ),
  );
}

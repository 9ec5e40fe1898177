// Walking a program's properties: every property of a state (groups flattened), with where it sits.
import type { GroupItem, Program, ProgramState, PropertyItem } from './types';

export type PlacedProperty = { property: PropertyItem; state: ProgramState; group: GroupItem | null };

export function propertiesOf(state: ProgramState): PropertyItem[] {
  return state.items.flatMap((item) => (item.type === 'property' ? [item] : item.items));
}

export function allProperties(program: Program): PlacedProperty[] {
  return program.states.flatMap((state) =>
    state.items.flatMap((item): PlacedProperty[] =>
      item.type === 'property' ? [{ property: item, state, group: null }] : item.items.map((property) => ({ property, state, group: item })),
    ),
  );
}

export function powerOnState(program: Program): ProgramState | undefined {
  return program.states.find((s) => s.kind === 'powerOn');
}

// What the designer has selected on the canvas or in a state: one state, item or transition.
import { create } from 'zustand';

export type Selection =
  null | { kind: 'state'; stateId: string } | { kind: 'item'; stateId: string; itemId: string } | { kind: 'transition'; transitionId: string };

type SelectionStore = {
  selection: Selection;
  select: (selection: Selection) => void;
};

export const useSelectionStore = create<SelectionStore>()((set) => ({
  selection: null,
  select: (selection) => set({ selection }),
}));

/** The state the selection is in (a selected item's state too), for the transition widget. */
export const selectSelectedStateId = (s: SelectionStore): string | null =>
  s.selection?.kind === 'state' || s.selection?.kind === 'item' ? s.selection.stateId : null;

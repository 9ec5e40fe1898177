// Writing what a gizmo drags back into the program. Every change during a drag is applied at once
// (so the solver follows live); the whole gesture then counts as one undo step.
import { updateItem } from '../program/itemEdits';
import type { EditResult } from '../program/stateEdits';
import type { Program } from '../program/types';
import type { Goal } from '../solver/types';
import { useProgramStore } from '../store/programStore';

let gesture: { pastLength: number; before: Program } | null = null;

/** Call when a drag starts. */
export function beginGesture() {
  const { past, program } = useProgramStore.getState();
  gesture = { pastLength: past.length, before: program };
}

/** Call when a drag ends: the edits it made since `beginGesture` become a single undo step. */
export function endGesture() {
  const g = gesture;
  gesture = null;
  if (!g) return;
  const { past, program } = useProgramStore.getState();
  if (program === g.before || past.length <= g.pastLength + 1) return;
  useProgramStore.setState({ past: [...past.slice(0, g.pastLength), g.before] });
}

export function applyGizmoEdit(result: EditResult, key: string) {
  useProgramStore.getState().apply(result, key);
}

export function setGoal(propertyId: string, goal: Goal) {
  const store = useProgramStore.getState();
  applyGizmoEdit(updateItem(store.program, propertyId, { goal }), `gizmo:${propertyId}`);
}

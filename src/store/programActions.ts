// What the editor's controls do: each action runs a pure edit on the current program, commits it
// through the program store (undoable) and selects what it made. The one place the UI changes the
// program's content through (the program as a whole: documentActions.ts).
import { captureJointPose, captureLinkPose } from '../program/capturePose';
import { addShape, moveShape, removeShape, resizeShape, type EnvironmentKind } from '../program/environmentEdits';
import { addGroup, addProperty, moveItem, nudgeItem, removeItem, updateItem, type Place } from '../program/itemEdits';
import { placeStates } from '../program/layout';
import { addState, deleteStates, duplicateStates, findState, isRefusal, moveState, pasteStates, renameState, setCollapsed } from '../program/stateEdits';
import { addTransition, removeTransition, updateTransition } from '../program/transitionEdits';
import type { RobotNames } from '../program/behaviors';
import type { ProgramState, StateKind, Transition } from '../program/types';
import type { Goal, ObjectiveKindName, Transform, Vec3 } from '../solver/types';
import { liveStore } from './liveStore';
import { useProgramStore } from './programStore';
import { useRobotStore } from './robotStore';
import { useSelectionStore } from './selectionStore';
import { useUiStore } from './uiStore';

const program = () => useProgramStore.getState().program;
const apply = (...args: Parameters<ReturnType<typeof useProgramStore.getState>['apply']>) => useProgramStore.getState().apply(...args);
const select = (s: Parameters<ReturnType<typeof useSelectionStore.getState>['select']>[0]) => useSelectionStore.getState().select(s);

/**
 * Link names and movable joint names of the loaded robot, its end effector and its solved pose
 * (for filling new properties: they target the end effector and start where the robot is).
 */
export function robotNames(): RobotNames {
  const { info, endEffector } = useRobotStore.getState();
  if (!info) return { links: [], joints: [] };
  const state = liveStore.getState().lastState;
  return {
    links: info.links,
    joints: info.joints.filter((j) => j.kind !== 'fixed' && !j.mimics).map((j) => j.name),
    endEffector,
    poseOf: (link) => state?.frames.find((f) => f.link === link)?.world ?? null,
    jointValue: (joint) => solvedJoints().find((j) => j.name === joint)?.value ?? null,
  };
}

/** The last solved frame's joint values by name (none before the first frame). */
function solvedJoints(): { name: string; value: number }[] {
  const { lastState, jointNames } = liveStore.getState();
  return lastState ? jointNames.map((name, i) => ({ name, value: lastState.jointValues[i] })) : [];
}

/** An inspector edit of a property or group; quick edits with the same `key` merge into one undo step. */
export function editItem(itemId: string, patch: Parameters<typeof updateItem>[2], key?: string): void {
  apply(updateItem(program(), itemId, patch), key && `${itemId}.${key}`);
}

/** A gizmo's goal for a property; a drag's changes merge (and make one undo step inside a gesture). */
export function setGoal(propertyId: string, goal: Goal): void {
  apply(updateItem(program(), propertyId, { goal }), `gizmo:${propertyId}`);
}

/** A drag in the 3D view starts: its edits apply at once (the solver follows) and undo as one step. */
export const beginGesture = () => useProgramStore.getState().beginGesture();
/** The drag ends: its edits become one undo step. */
export const commitGesture = () => useProgramStore.getState().commitGesture();

export function renameStateTo(stateId: string, name: string, key?: string): void {
  apply(renameState(program(), stateId, name), key);
}

export function setStateCollapsed(stateId: string, collapsed: boolean): void {
  apply(setCollapsed(program(), stateId, collapsed));
}

/** States dragged on the canvas, in one undo step; a position the state refuses is left out. */
export function moveStatesTo(positions: Record<string, { x: number; y: number }>): void {
  let next = program();
  for (const [id, position] of Object.entries(positions)) {
    const moved = moveState(next, id, position);
    if (!isRefusal(moved)) next = moved;
  }
  apply(next);
}

/** Every state placed as an automatic layout says, as one undo step. */
export function placeStatesAt(positions: Record<string, { x: number; y: number }>): boolean {
  return apply(placeStates(program(), positions));
}

export function editTransition(transitionId: string, patch: Parameters<typeof updateTransition>[2], key?: string): void {
  apply(updateTransition(program(), transitionId, patch), key && `${transitionId}.${key}`);
}

export function deleteTransition(transitionId: string): void {
  apply(removeTransition(program(), transitionId));
}

/** A new obstacle in front of the robot; returns its name (null when refused). */
export function addObstacle(kind: EnvironmentKind): string | null {
  const { program: next, name } = addShape(program(), kind);
  return apply(next) ? name : null;
}

export function removeObstacle(name: string): boolean {
  return apply(removeShape(program(), name));
}

/** An obstacle dragged (moved or turned) in the 3D view; the drag's changes merge. */
export function moveObstacle(name: string, pose: Transform): void {
  apply(moveShape(program(), name, pose), `env:${name}`);
}

/** An obstacle scaled in the 3D view by `factor` along its axes. */
export function resizeObstacle(name: string, factor: Vec3): void {
  apply(resizeShape(program(), name, factor), `env:${name}`);
}

export function addStateAt(kind: StateKind, position: { x: number; y: number }): string | null {
  const r = addState(program(), kind, position);
  if (isRefusal(r)) return (apply(r), null);
  apply(r.program);
  select({ kind: 'state', stateId: r.id });
  return r.id;
}

export function addBehaviorAt(kind: ObjectiveKindName, place: Place): string | null {
  const r = addProperty(program(), kind, place, robotNames());
  if (isRefusal(r)) return (apply(r), null);
  apply(r.program);
  select({ kind: 'item', stateId: place.stateId, itemId: r.id });
  return r.id;
}

/** Dropping a behaviour on empty canvas: a new state holding it. */
export function addStateWithBehavior(kind: ObjectiveKindName, position: { x: number; y: number }): void {
  const s = addState(program(), 'state', position);
  if (isRefusal(s)) return void apply(s);
  const r = addProperty(s.program, kind, { stateId: s.id, groupId: null }, robotNames());
  if (isRefusal(r)) return void apply(r);
  apply(r.program);
  select({ kind: 'item', stateId: s.id, itemId: r.id });
}

/**
 * "Use current pose": the robot's solved pose becomes goals of `stateId`, as one undoable edit:
 * a Joint Match per actuated joint, or a Position and an Orientation Match of `link`.
 */
export function captureCurrentPose(stateId: string, what: { joints: true } | { link: string }): boolean {
  const state = liveStore.getState().lastState;
  let r;
  if ('link' in what) r = captureLinkPose(program(), stateId, what.link, state?.frames.find((f) => f.link === what.link)?.world ?? null);
  else {
    const actuated = new Set(robotNames().joints);
    r = captureJointPose(
      program(),
      stateId,
      solvedJoints().filter((j) => actuated.has(j.name)),
    );
  }
  if (!apply(r)) return false;
  useUiStore.getState().notify('Captured the current pose (Undo takes it back).');
  return true;
}

export function addGroupAt(place: Place): void {
  const r = addGroup(program(), place);
  if (isRefusal(r)) return void apply(r);
  apply(r.program);
  select({ kind: 'item', stateId: place.stateId, itemId: r.id });
}

export function moveItemTo(itemId: string, place: Place): void {
  apply(moveItem(program(), itemId, place));
}

export function nudgeSelectedItem(itemId: string, delta: -1 | 1): void {
  apply(nudgeItem(program(), itemId, delta));
}

export function connect(from: string, to: string): string | null {
  const r = addTransition(program(), from, to);
  if (isRefusal(r)) return (apply(r), null);
  apply(r.program);
  select({ kind: 'transition', transitionId: r.id });
  return r.id;
}

/** Deletes whatever is selected (Delete key). */
export function deleteSelection(): void {
  const sel = useSelectionStore.getState().selection;
  if (!sel) return;
  if (sel.kind === 'state') {
    if (apply(deleteStates(program(), [sel.stateId]))) select(null);
  } else if (sel.kind === 'item') {
    if (apply(removeItem(program(), sel.itemId))) select({ kind: 'state', stateId: sel.stateId });
  } else if (apply(removeTransition(program(), sel.transitionId))) select(null);
}

export function duplicateSelection(): void {
  const id = selectedStateId();
  if (!id) return;
  const r = duplicateStates(program(), [id]);
  apply(r.program);
  select({ kind: 'state', stateId: r.ids[0] });
}

type Clipboard = { states: ProgramState[]; transitions: Transition[] };
let clipboard: Clipboard | null = null;

function selectedStateId(): string | null {
  const sel = useSelectionStore.getState().selection;
  return sel?.kind === 'state' ? sel.stateId : null;
}

export function copySelection(): void {
  const id = selectedStateId();
  const state = id ? findState(program(), id) : undefined;
  if (!state) return;
  clipboard = { states: [structuredClone(state)], transitions: [] };
  useUiStore.getState().notify(`Copied ${state.name}.`);
}

export function pasteClipboard(): void {
  if (!clipboard) return void useUiStore.getState().notify('Nothing to paste: select a state and copy it first.');
  const r = pasteStates(program(), clipboard.states, clipboard.transitions);
  apply(r.program);
  select({ kind: 'state', stateId: r.ids[0] });
}

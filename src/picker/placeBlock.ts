// Using a block without dragging (click or Enter): where it goes follows the selection.
import type { Block } from '../editor/blockDrag';
import { findItem } from '../program/itemEdits';
import { addBehaviorAt, addGroupAt, addStateAt } from '../store/programActions';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { useUiStore } from '../store/uiStore';

/** A free spot right of the rightmost state. */
function freeSpot(): { x: number; y: number } {
  const states = useProgramStore.getState().program.states;
  const x = Math.max(0, ...states.map((s) => s.position.x)) + 260;
  return { x, y: 80 + (states.length % 3) * 60 };
}

export function placeBlock(block: Block): void {
  if (block.type === 'structure' && block.structure !== 'group') return void addStateAt(block.structure, freeSpot());
  const sel = useSelectionStore.getState().selection;
  const stateId = sel && sel.kind !== 'transition' ? sel.stateId : null;
  if (!stateId) return useUiStore.getState().notify('Select a state first (or drag the block onto one).', 'error');
  if (block.type === 'structure') return addGroupAt({ stateId, groupId: null });
  // into the selected group, or right after the selected property
  const found = sel?.kind === 'item' ? findItem(useProgramStore.getState().program, sel.itemId) : undefined;
  if (found?.item.type === 'group') return void addBehaviorAt(block.kind, { stateId, groupId: found.item.id });
  if (found) return void addBehaviorAt(block.kind, { stateId, groupId: found.group?.id ?? null, index: found.index + 1 });
  addBehaviorAt(block.kind, { stateId, groupId: null });
}

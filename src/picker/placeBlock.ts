// Using a block without dragging (click or Enter): where it goes follows the selection.
import type { Block } from '../editor/blockDrag';
import { addStateInView } from '../editor/canvasView';
import { findItem } from '../program/itemEdits';
import { addBehaviorAt, addGroupAt } from '../store/programActions';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { useUiStore } from '../store/uiStore';

export function placeBlock(block: Block): void {
  // a state goes beside the selected state or in the middle of the view, free of others, and is shown
  if (block.type === 'structure' && block.structure !== 'group') return void addStateInView(block.structure);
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

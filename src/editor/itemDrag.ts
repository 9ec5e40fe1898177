// Dropping on a state's item list: a dragged item moves, a dragged block is added, at `place`.
import type { Place } from '../program/itemEdits';
import { addBehaviorAt, addGroupAt, moveItemTo } from '../store/programActions';
import { useUiStore } from '../store/uiStore';
import { hasBlock, readBlock } from './blockDrag';

export const ITEM_MIME = 'application/x-brio-item';

export function writeItem(e: React.DragEvent, itemId: string): void {
  e.dataTransfer.setData(ITEM_MIME, itemId);
  e.dataTransfer.effectAllowed = 'move';
}

export const acceptsDrop = (e: React.DragEvent) => hasBlock(e) || e.dataTransfer.types.includes(ITEM_MIME);

/** Handles a drop at `place`; returns false when the drag was not ours. */
export function dropAt(e: React.DragEvent, place: Place): boolean {
  const itemId = e.dataTransfer.getData(ITEM_MIME);
  if (itemId) {
    moveItemTo(itemId, place);
    return true;
  }
  const block = readBlock(e);
  if (!block) return false;
  if (block.type === 'behavior') addBehaviorAt(block.kind, place);
  else if (block.structure === 'group') addGroupAt({ ...place, groupId: null });
  else useUiStore.getState().notify('Drop states on the empty canvas, not into a state.', 'error');
  return true;
}

/** Props that make an element a drop target for items and blocks. */
export function dropTarget(place: Place, onOver?: (over: boolean) => void) {
  return {
    onDragOver: (e: React.DragEvent) => {
      if (!acceptsDrop(e)) return;
      e.preventDefault();
      e.stopPropagation();
      onOver?.(true);
    },
    onDragLeave: () => onOver?.(false),
    onDrop: (e: React.DragEvent) => {
      onOver?.(false);
      if (dropAt(e, place)) {
        e.preventDefault();
        e.stopPropagation();
      }
    },
  };
}

// The drag payload of a block from the picker, carried in the HTML drag-and-drop data.
import type { StateKind } from '../program/types';
import type { ObjectiveKindName } from '../solver/types';

export type Block = { type: 'structure'; structure: StateKind | 'group' } | { type: 'behavior'; kind: ObjectiveKindName };

export const BLOCK_MIME = 'application/x-brio-block';

export function writeBlock(e: React.DragEvent, block: Block): void {
  e.dataTransfer.setData(BLOCK_MIME, JSON.stringify(block));
  e.dataTransfer.effectAllowed = 'copy';
}

export function readBlock(e: React.DragEvent): Block | null {
  const text = e.dataTransfer.getData(BLOCK_MIME);
  if (!text) return null;
  try {
    return JSON.parse(text) as Block;
  } catch {
    return null;
  }
}

export const hasBlock = (e: React.DragEvent) => e.dataTransfer.types.includes(BLOCK_MIME);

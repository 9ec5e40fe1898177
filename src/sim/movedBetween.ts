// Whether a solved frame draws differently from the one before (DrawOnChange asks for a frame then).
import type { FrameState } from '../worker/protocol';

const same = (a: readonly number[], b: readonly number[]) => a.length === b.length && a.every((v, i) => v === b[i]);

/** Whether `next` draws differently from `prev`: joints, base pose or proximity pairs. */
export function movedBetween(prev: FrameState | null, next: FrameState | null): boolean {
  if (!prev || !next) return prev !== next;
  return (
    !same(prev.jointValues, next.jointValues) ||
    !same(prev.origin.translation, next.origin.translation) ||
    !same(prev.origin.rotation, next.origin.rotation) ||
    next.proximity.length > 0 ||
    prev.proximity.length > 0
  );
}

// The rectangles of every state on the canvas but `source` and `target` (what a transition between
// those two must not run through). Re-renders only when one of them moves or changes size.
import { useStore } from '@xyflow/react';
import { useMemo } from 'react';
import type { Rect } from './edgeRoute';

export function useOtherStateRects(source: string, target: string): Rect[] {
  const key = useStore((s) => {
    const parts: string[] = [];
    for (const n of s.nodeLookup.values()) {
      if (n.id === source || n.id === target) continue;
      const { x, y } = n.internals.positionAbsolute;
      parts.push(`${x},${y},${n.measured.width ?? 0},${n.measured.height ?? 0}`);
    }
    return parts.join(' ');
  });
  return useMemo(
    () =>
      key === ''
        ? []
        : key.split(' ').map((part) => {
            const [x, y, width, height] = part.split(',').map(Number);
            return { x, y, width, height };
          }),
    [key],
  );
}

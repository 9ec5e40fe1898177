// The canvas's minimap, shown only while some state is off screen (a fitted program needs none, and
// the map would cover part of it).
import { MiniMap, useStore } from '@xyflow/react';
import type { StateNodeType } from './StateNode';

const minimapColor = (n: { data: unknown }) => {
  const kind = (n.data as StateNodeType['data']).state.kind;
  return kind === 'powerOn' ? '#22c55e' : kind === 'powerOff' ? '#ef4444' : '#f59e0b';
};

export function OverviewMap() {
  const offScreen = useStore((s) => {
    const [tx, ty, zoom] = s.transform;
    for (const n of s.nodeLookup.values()) {
      const { x, y } = n.internals.positionAbsolute;
      const [left, top] = [x * zoom + tx, y * zoom + ty];
      if (left < 0 || top < 0 || left + (n.measured.width ?? 0) * zoom > s.width || top + (n.measured.height ?? 0) * zoom > s.height) return true;
    }
    return false;
  });
  if (!offScreen) return null;
  return (
    <MiniMap
      pannable
      zoomable
      ariaLabel="State machine minimap"
      nodeColor={minimapColor}
      style={{ width: 150, height: 96 }}
      bgColor="#151a24"
      maskColor="rgba(10, 12, 18, 0.55)"
    />
  );
}

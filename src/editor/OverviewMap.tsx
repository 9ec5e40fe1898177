// The canvas's minimap, shown only while some state is off screen (a fitted program needs none, and
// the map would cover part of it). Ours, not React Flow's MiniMap: that one subscribes to the store
// once per state and re-renders its whole map when the program's bounds change, several ms per edit
// of a 200-state program. Here one subscription reads every state's rectangle as numbers, and the
// map is three paths (one per kind of state) and the view's mask. Click or drag on it to move the
// view there; the wheel zooms (as much as it does over the canvas).
import { Panel, useReactFlow, useStore, type ReactFlowState } from '@xyflow/react';
import { useMemo, useRef } from 'react';
import type { StateNodeType } from './StateNode';
import { nodeRect, viewRect } from './canvasView';
import { sameNumbers } from './edgeGeometry';
import { contains } from './placement';

const [WIDTH, HEIGHT] = [150, 96];
const KINDS = ['state', 'powerOn', 'powerOff'] as const;
const COLOR: Record<(typeof KINDS)[number], string> = { state: '#f59e0b', powerOn: '#22c55e', powerOff: '#ef4444' };

/**
 * Every state's rectangle (whole canvas px: the map draws a canvas px at a fraction of a screen px)
 * and kind: x, y, width, height, kind index, five numbers a state.
 */
function stateRects(s: ReactFlowState): number[] {
  const out: number[] = [];
  for (const n of s.nodeLookup.values()) {
    const kind = (n.internals.userNode.data as StateNodeType['data']).state.kind;
    const r = nodeRect(n);
    out.push(Math.round(r.x), Math.round(r.y), Math.round(r.width), Math.round(r.height), KINDS.indexOf(kind));
  }
  return out;
}

/** The view in canvas coordinates: x, y, width, height. */
const viewNumbers = (s: ReactFlowState): number[] => {
  const { x, y, width, height } = viewRect(s);
  return [x, y, width, height];
};

/** Whether some state lies (partly) outside the view `v`. */
function someOffScreen(rects: number[], v: number[]): boolean {
  const view = { x: v[0], y: v[1], width: v[2], height: v[3] };
  for (let i = 0; i < rects.length; i += 5) if (!contains(view, { x: rects[i], y: rects[i + 1], width: rects[i + 2], height: rects[i + 3] })) return true;
  return false;
}

export function OverviewMap() {
  const rects = useStore(stateRects, sameNumbers);
  const view = useStore(viewNumbers, sameNumbers);
  if (rects.length === 0 || view[2] <= 0 || !someOffScreen(rects, view)) return null;
  return <Minimap rects={rects} view={view} />;
}

function Minimap({ rects, view }: { rects: number[]; view: number[] }) {
  const flow = useReactFlow();
  const svg = useRef<SVGSVGElement>(null);
  const paths = useMemo(() => {
    const d: string[][] = KINDS.map(() => []);
    for (let i = 0; i < rects.length; i += 5) d[rects[i + 4]].push(`M${rects[i]} ${rects[i + 1]}h${rects[i + 2]}v${rects[i + 3]}h${-rects[i + 2]}z`);
    return d.map((parts) => parts.join(''));
  }, [rects]);
  // the box holding every state and the view, fitted to the map with a margin
  // plain assignments: destructuring ones made two arrays a state, several renders an edit
  let [left, top, right, bottom] = [view[0], view[1], view[0] + view[2], view[1] + view[3]];
  for (let i = 0; i < rects.length; i += 5) {
    left = Math.min(left, rects[i]);
    top = Math.min(top, rects[i + 1]);
    right = Math.max(right, rects[i] + rects[i + 2]);
    bottom = Math.max(bottom, rects[i + 1] + rects[i + 3]);
  }
  const scale = Math.max((right - left) / WIDTH, (bottom - top) / HEIGHT);
  const margin = 5 * scale;
  const [w, h] = [WIDTH * scale + 2 * margin, HEIGHT * scale + 2 * margin];
  const [x, y] = [(left + right) / 2 - w / 2, (top + bottom) / 2 - h / 2];

  /** The canvas point under the pointer. */
  const at = (e: { clientX: number; clientY: number }) => {
    const box = svg.current!.getBoundingClientRect();
    return { x: x + ((e.clientX - box.left) / box.width) * w, y: y + ((e.clientY - box.top) / box.height) * h };
  };
  const moveTo = (e: React.PointerEvent) => {
    const p = at(e);
    void flow.setCenter(p.x, p.y, { zoom: flow.getZoom() });
  };
  return (
    <Panel position="bottom-right" className="react-flow__minimap" style={{ width: WIDTH, height: HEIGHT, background: '#151a24' }}>
      <svg
        ref={svg}
        className="react-flow__minimap-svg overview-map"
        width={WIDTH}
        height={HEIGHT}
        viewBox={`${x} ${y} ${w} ${h}`}
        role="img"
        aria-label="State machine minimap"
        onPointerDown={(e) => (e.currentTarget.setPointerCapture(e.pointerId), moveTo(e))}
        onPointerMove={(e) => e.buttons === 1 && moveTo(e)}
        onWheel={(e) => void flow.zoomTo(flow.getZoom() * 2 ** (-e.deltaY / 500))}
      >
        {paths.map((d, k) => d && <path key={KINDS[k]} d={d} fill={COLOR[KINDS[k]]} />)}
        <path
          d={`M${x},${y}h${w}v${h}h${-w}z M${view[0]},${view[1]}h${view[2]}v${view[3]}h${-view[2]}z`}
          fill="rgba(10, 12, 18, 0.55)"
          fillRule="evenodd"
          pointerEvents="none"
        />
      </svg>
    </Panel>
  );
}

// A transition on the canvas: an arrow with a label button saying its trigger and blend.
import { BaseEdge, EdgeLabelRenderer, getBezierPath, type Edge, type EdgeProps } from '@xyflow/react';
import type { Transition } from '../program/types';
import { useTimerRemaining } from '../store/playbackStore';
import { useSelectionStore } from '../store/selectionStore';

export type TransitionEdgeType = Edge<{ transition: Transition; fromName: string; toName: string }, 'transition'>;

export function triggerLabel(t: Transition): string {
  return t.trigger.type === 'event' ? `on “${t.trigger.label}”` : `after ${t.trigger.seconds} s`;
}

export function TransitionEdge({ id, sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition, markerEnd, data, selected }: EdgeProps<TransitionEdgeType>) {
  const [path, labelX, labelY] = getBezierPath({ sourceX, sourceY, targetX, targetY, sourcePosition, targetPosition });
  const select = useSelectionStore((s) => s.select);
  const remaining = useTimerRemaining(id);
  if (!data) return null;
  const t = data.transition;
  return (
    <>
      <BaseEdge id={id} path={path} markerEnd={markerEnd} className={selected ? 'edge-selected' : undefined} />
      <EdgeLabelRenderer>
        <button
          type="button"
          className={`edge-label nodrag nopan trigger-${t.trigger.type}${selected ? ' selected' : ''}`}
          style={{ transform: `translate(-50%, -50%) translate(${labelX}px, ${labelY}px)` }}
          aria-label={`Transition ${data.fromName} to ${data.toName}: ${t.trigger.type === 'event' ? `event ${t.trigger.label}` : `after ${t.trigger.seconds} s`}, blend ${t.blend} s`}
          onClick={() => select({ kind: 'transition', transitionId: t.id })}
        >
          {triggerLabel(t)}
          <span className="edge-blend"> · {t.blend} s</span>
          {remaining !== null && <span className="edge-countdown" data-testid={`countdown-${t.id}`}> · fires in {remaining.toFixed(1)} s</span>}
        </button>
      </EdgeLabelRenderer>
    </>
  );
}

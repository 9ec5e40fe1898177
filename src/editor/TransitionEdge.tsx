// A transition on the canvas: an arrow from border to border of its states (edgeRoute: transitions
// between the same two states bent apart), with a label button saying its trigger and blend.
import { BaseEdge, EdgeLabelRenderer, type Edge, type EdgeProps } from '@xyflow/react';
import { estimateLabelWidth, LABEL_HEIGHT, transitionLabel, triggerLabel } from '../program/layout';
import type { Transition } from '../program/types';
import { useTimerRemaining } from '../store/playbackStore';
import { useSelectionStore } from '../store/selectionStore';
import { routeEdge, type Lane } from './edgeRoute';
import { useEdgeGeometry } from './useEdgeGeometry';

export type TransitionEdgeType = Edge<{ transition: Transition; fromName: string; toName: string; lane: Lane }, 'transition'>;

const NO_LANE: Lane = { index: 0, count: 1, forward: true, widestLabel: '' };

export function TransitionEdge({ id, source, target, markerEnd, data, selected }: EdgeProps<TransitionEdgeType>) {
  const geometry = useEdgeGeometry(source, target, data?.lane ?? NO_LANE);
  const select = useSelectionStore((s) => s.select);
  const remaining = useTimerRemaining(id);
  if (!data || !geometry) return null;
  const t = data.transition;
  const { from, to, others } = geometry;
  const route = routeEdge(from, to, data.lane, { width: estimateLabelWidth(data.lane.widestLabel), height: LABEL_HEIGHT }, others);
  const spoken = `Transition ${data.fromName} to ${data.toName}: ${t.trigger.type === 'event' ? `event ${t.trigger.label}` : `after ${t.trigger.seconds} s`}, blend ${t.blend} s`;
  return (
    <>
      <BaseEdge id={id} path={route.path} markerEnd={markerEnd} className={selected ? 'edge-selected' : undefined} />
      <EdgeLabelRenderer>
        <button
          type="button"
          className={`edge-label nodrag nopan trigger-${t.trigger.type}${selected ? ' selected' : ''}`}
          style={{ transform: `translate(-50%, -50%) translate(${route.labelX}px, ${route.labelY}px)` }}
          aria-label={spoken}
          title={transitionLabel(t)}
          onClick={() => select({ kind: 'transition', transitionId: t.id })}
        >
          <span className="edge-trigger">{triggerLabel(t)}</span>
          <span className="edge-blend"> · {t.blend} s</span>
          {remaining !== null && (
            <span className="edge-countdown" data-testid={`countdown-${t.id}`}>
              {' '}
              · fires in {remaining.toFixed(1)} s
            </span>
          )}
        </button>
      </EdgeLabelRenderer>
    </>
  );
}

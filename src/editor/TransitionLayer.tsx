// The transitions on the canvas, drawn by us inside React Flow's view (its edge-label layer, under
// the states): one svg of arrows from border to border of their states (edgeRoute: transitions
// between the same two states bent apart, bent round states in their way) and a label button per
// transition saying its trigger and blend. React Flow's own edges cost some 40 hooks and several
// store subscriptions each; here one subscription routes them all (RouteBook), and an edit
// re-renders the transitions whose routes it changed.
import { EdgeLabelRenderer, useStore, useStoreApi } from '@xyflow/react';
import { memo, useCallback, useId, useMemo } from 'react';
import { estimateLabelWidth, transitionLabel, triggerLabel } from '../program/layout';
import type { Transition } from '../program/types';
import { usePlaybackStore, useTimerRemaining } from '../store/playbackStore';
import { useSelectionStore } from '../store/selectionStore';
import type { Lane, Route } from './edgeRoute';
import { spreadLabels } from './labelSpread';
import { RouteBook } from './routeBook';

type Props = {
  transitions: Transition[];
  lanes: Record<string, Lane>;
  /** The names of the states the transitions join, by id. */
  names: Record<string, string>;
  selectedId: string | null;
};

/** A click on a transition's path or label selects it (one handler for all: each carries its id). */
function selectClicked(e: React.MouseEvent) {
  const id = (e.target as Element).closest('[data-transition-id]')?.getAttribute('data-transition-id');
  if (id) useSelectionStore.getState().select({ kind: 'transition', transitionId: id });
}

/** Re-renders when the transitions, their lanes, names or the selection change (not on every edit of the states), or when a route does. */
export const TransitionLayer = memo(function TransitionLayer({ transitions, lanes, names, selectedId }: Props) {
  const book = useMemo(() => new RouteBook(), []);
  book.setTransitions(transitions, lanes);
  // re-renders when a route changed; the routes of transitions new since the last change come from the store as it is
  const store = useStoreApi();
  useStore(useCallback((s) => book.update(s), [book]));
  const revision = book.update(store.getState());
  // the labels kept off each other (labelSpread), placed again only when a route or a label's text changed
  const places = useMemo(
    () =>
      spreadLabels(
        transitions.map((t) => ({ route: book.route(t.id), width: Math.min(LABEL_MAX_WIDTH, estimateLabelWidth(transitionLabel(t))), ends: book.ends(t.id) })),
      ),
    // eslint-disable-next-line react-hooks/exhaustive-deps -- `revision` says when the book's routes changed
    [book, revision, transitions],
  );
  const timers = usePlaybackStore((s) => s.timers);
  const arrowId = `transition-arrow-${useId().replace(/:/g, '')}`;
  return (
    <EdgeLabelRenderer>
      <div className="transitions" onClick={selectClicked}>
        <svg className="transition-paths" aria-hidden="true">
          <defs>
            <marker
              id={arrowId}
              className="transition-arrow"
              markerWidth="18"
              markerHeight="18"
              viewBox="-10 -10 20 20"
              orient="auto-start-reverse"
              refX="0"
              refY="0"
            >
              <polyline strokeLinecap="round" strokeLinejoin="round" strokeWidth="1" points="-5,-4 0,0 -5,4 -5,-4" />
            </marker>
          </defs>
          {transitions.map((t) => (
            <TransitionPath key={t.id} id={t.id} route={book.route(t.id)} selected={t.id === selectedId} arrow={`url(#${arrowId})`} />
          ))}
        </svg>
        {transitions.map((t, i) => {
          const at = places[i]; // null while one of its states is not on the canvas
          return (
            at && (
              <TransitionLabel
                key={t.id}
                transition={t}
                x={at.x}
                y={at.y}
                fromName={names[t.from] ?? t.from}
                toName={names[t.to] ?? t.to}
                selected={t.id === selectedId}
                timed={timers.some((timer) => timer.transitionId === t.id)}
              />
            )
          );
        })}
      </div>
    </EdgeLabelRenderer>
  );
});

const TransitionPath = memo(function TransitionPath({ id, route, selected, arrow }: { id: string; route: Route | null; selected: boolean; arrow: string }) {
  if (!route) return null;
  return (
    <g className={`transition${selected ? ' selected' : ''}`} data-transition-id={id}>
      <path className="transition-path" d={route.path} markerEnd={arrow} />
      <path className="transition-hit" d={route.path} />
    </g>
  );
});

/**
 * Label texts up to this many characters fit its LABEL_MAX_WIDTH whatever their letters (11 px, ~10.5 px
 * the widest letter): only a longer one gets the clip that ends it in an ellipsis
 * (`.edge-label.long`), as a clip is a paint chunk boundary of its own.
 */
const LABEL_FITS = 19;
/** A label's widest (`.edge-label`'s max-width in editor.css): a longer text ends in an ellipsis. */
const LABEL_MAX_WIDTH = 220;
/** The label's text beside its trigger and blend while its timer runs (` · fires in 0.4 s`). */
const COUNTDOWN_CHARS = 17;

/** `x`, `y`: the label's centre (labelSpread), as numbers: a label placed again at the same place does not re-render. */
type LabelProps = { transition: Transition; x: number; y: number; fromName: string; toName: string; selected: boolean; timed: boolean };

const TransitionLabel = memo(function TransitionLabel({ transition: t, x, y, fromName, toName, selected, timed }: LabelProps) {
  const long = transitionLabel(t).length + (timed ? COUNTDOWN_CHARS : 0) > LABEL_FITS;
  const spoken = `Transition ${fromName} to ${toName}: ${t.trigger.type === 'event' ? `event ${t.trigger.label}` : `after ${t.trigger.seconds} s`}, blend ${t.blend} s`;
  // centred on its point by the flex box there, not by a transform (a paint chunk boundary of its own)
  return (
    <div className="edge-label-at" style={{ left: x, top: y }}>
      <button
        type="button"
        className={`edge-label nodrag nopan trigger-${t.trigger.type}${selected ? ' selected' : ''}${long ? ' long' : ''}`}
        aria-label={spoken}
        title={transitionLabel(t)}
        data-transition-id={t.id}
      >
        <span className="edge-trigger">{triggerLabel(t)}</span>
        <span className="edge-blend"> · {t.blend} s</span>
        {timed && <Countdown transitionId={t.id} />}
      </button>
    </div>
  );
});

/** The seconds left on a running timer of the transition (only labels whose transition has one subscribe). */
function Countdown({ transitionId }: { transitionId: string }) {
  const remaining = useTimerRemaining(transitionId);
  if (remaining === null) return null;
  return (
    <span className="edge-countdown" data-testid={`countdown-${transitionId}`}>
      {' '}
      · fires in {remaining.toFixed(1)} s
    </span>
  );
}

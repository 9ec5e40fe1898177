// The active state's event transitions as buttons (and number keys 1–9) to fire simulated events,
// with each timed transition's countdown.
import { useEffect, useMemo } from 'react';
import { selectIsRunning, usePlaybackStore, useTimerRemaining } from '../../store/playbackStore';
import { useProgramStore } from '../../store/programStore';
import { isTyping } from '../../ui/isTyping';

export function EventButtons() {
  const activeStateId = usePlaybackStore((s) => s.activeStateId);
  const send = usePlaybackStore((s) => s.send);
  const transitions = useProgramStore((s) => s.program.transitions);
  const states = useProgramStore((s) => s.program.states);
  const outgoing = useMemo(() => transitions.filter((t) => t.from === activeStateId), [transitions, activeStateId]);
  const events = useMemo(() => [...new Set(outgoing.flatMap((t) => (t.trigger.type === 'event' ? [t.trigger.label] : [])))], [outgoing]);
  const timers = outgoing.filter((t) => t.trigger.type === 'timer');
  const live = usePlaybackStore(selectIsRunning);

  useEffect(() => {
    if (!live) return;
    const onKey = (e: KeyboardEvent) => {
      if (isTyping(e.target) || e.ctrlKey || e.metaKey || e.altKey) return;
      const n = Number(e.key);
      if (Number.isInteger(n) && n >= 1 && n <= events.length) {
        e.preventDefault();
        send({ type: 'fire', label: events[n - 1] });
      }
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [live, events, send]);

  if (!live) return null;
  const name = (id: string) => states.find((s) => s.id === id)?.name ?? id;
  return (
    <div className="event-buttons" role="group" aria-label="Simulated events">
      <span className="active-state">
        in <strong data-testid="active-state">{activeStateId ? name(activeStateId) : '—'}</strong>
      </span>
      {events.map((label, i) => (
        <button type="button" key={label} onClick={() => send({ type: 'fire', label })} title={`Fire "${label}" (key ${i + 1})`}>
          <kbd>{i + 1}</kbd> {label}
        </button>
      ))}
      {timers.map((t) => (
        <Countdown key={t.id} transitionId={t.id} to={name(t.to)} />
      ))}
      {events.length === 0 && timers.length === 0 && <span className="muted">no way out of this state</span>}
    </div>
  );
}

function Countdown({ transitionId, to }: { transitionId: string; to: string }) {
  const remaining = useTimerRemaining(transitionId);
  if (remaining === null) return null;
  return (
    <span className="countdown" data-transition={transitionId}>
      → {to} in {remaining.toFixed(1)} s
    </span>
  );
}

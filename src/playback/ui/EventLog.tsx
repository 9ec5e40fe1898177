// Every transition of the run with its time, rejected events included, newest last.
import { useEffect, useRef } from 'react';
import { usePlaybackStore } from '../../store/playbackStore';
import { useProgramStore } from '../../store/programStore';
import { describeEntry } from '../trajectory';

export function EventLog() {
  const log = usePlaybackStore((s) => s.log);
  const states = useProgramStore((s) => s.program.states);
  const list = useRef<HTMLOListElement>(null);
  useEffect(() => {
    list.current?.lastElementChild?.scrollIntoView({ block: 'nearest' });
  }, [log]);
  const name = (id: string) => states.find((s) => s.id === id)?.name ?? id;
  return (
    <section className="event-log" aria-label="Event log">
      <h3>Event log</h3>
      {log.length === 0 ? (
        <p className="muted">Press Play: every transition and event shows here with its time.</p>
      ) : (
        <ol ref={list}>
          {log.map((e, i) => (
            <li key={i} className={`log-${e.kind}`}>
              <time>{e.time.toFixed(2)} s</time> {describeEntry(e, name)}
            </li>
          ))}
        </ol>
      )}
    </section>
  );
}

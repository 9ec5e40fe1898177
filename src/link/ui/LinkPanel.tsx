// The Robot link panel: the server's URL, connect/disconnect, the status (server, topics, publish
// rate, round trip), the three topics and the command rate (saved per browser), and Arm. Nothing is
// published before Arm; the message line says why publishing stopped or arming was refused.
import { useId, useState, type FormEvent } from 'react';
import { usePlaybackStore } from '../../store/playbackStore';
import { urlProblem } from '../foxgloveLink';
import { armLink, connectLink, disconnectLink, updateLinkSettings } from '../linkController';
import { LINK_RATES, topicProblem } from '../linkSettings';
import { useLinkStore } from '../linkStore';
import type { LinkTopics } from '../types';
import { describeLinkStatus, describePublishing } from './statusText';
import './link.css';

export function LinkPanel() {
  const status = useLinkStore((s) => s.status);
  const settings = useLinkStore((s) => s.settings);
  const armed = useLinkStore((s) => s.armed);
  const message = useLinkStore((s) => s.message);
  const perSecond = useLinkStore((s) => s.publishedPerSecond);
  const lastEvent = useLinkStore((s) => s.lastEvent);
  const robotJoints = useLinkStore((s) => s.robotJoints);
  const speed = usePlaybackStore((s) => s.speed);
  const [url, setUrl] = useState(settings.url);
  const id = useId();
  const open = status.phase !== 'idle' && status.phase !== 'failed';
  const connected = status.phase === 'connected';
  const badUrl = urlProblem(url);
  // Arming checks the program's joint names against the robot's, so it waits for its first joint state.
  const awaitingJoints = connected && !robotJoints;

  const connect = () => {
    if (badUrl) return;
    updateLinkSettings({ url });
    connectLink();
  };
  const submit = (e: FormEvent) => {
    e.preventDefault();
    if (open) disconnectLink();
    else connect();
  };
  return (
    <section className="link-panel" aria-label="Robot link">
      <form className="link-row" onSubmit={submit}>
        <label htmlFor={`${id}-url`}>Server</label>
        <input
          id={`${id}-url`}
          value={url}
          onChange={(e) => setUrl(e.target.value)}
          disabled={open}
          title={url}
          spellCheck={false}
          aria-invalid={!!badUrl}
          aria-describedby={`${id}-status`}
        />
        <button type="submit" disabled={!open && !!badUrl}>
          {open ? 'Disconnect' : 'Connect'}
        </button>
        <button
          type="button"
          className="link-arm"
          onClick={armLink}
          disabled={!connected || armed || awaitingJoints}
          aria-describedby={`${id}-message`}
          title={armTitle(speed, awaitingJoints)}
        >
          {armed ? 'Armed' : 'Arm'}
        </button>
      </form>
      <p id={`${id}-status`} className="link-status" role="status" data-phase={status.phase}>
        <span className="link-dot" aria-hidden="true" /> {!open && badUrl ? badUrl : describeLinkStatus(status)}
        {connected && (
          <>
            {' '}
            · <strong data-armed={armed}>{describePublishing(armed, perSecond, status.canPublish)}</strong>
          </>
        )}
      </p>
      <p id={`${id}-message`} className="link-message" role="alert">
        {message}
      </p>
      {connected && lastEvent && (
        <p className="muted" data-testid="link-last-event">
          Last robot event: “{lastEvent.label.slice(0, 60)}”{lastEvent.playbackTime !== null && ` at ${lastEvent.playbackTime.toFixed(2)} s`}
        </p>
      )}
      <TopicFields disabled={open} />
      {connected && status.topics.length > 0 && (
        <details className="link-topics">
          <summary>Server topics ({status.topics.length})</summary>
          <ul>
            {status.topics.map((t) => (
              <li key={t.topic}>
                <code>{t.topic}</code> {t.schemaName} ({t.encoding})
              </li>
            ))}
          </ul>
        </details>
      )}
    </section>
  );
}

function armTitle(speed: number, awaitingJoints: boolean): string {
  if (awaitingJoints) return "waiting for the robot's first joint state: its joint names are checked before arming";
  if (speed !== 1) return 'a robot is only commanded at speed ×1';
  return 'Check the joint names, then publish every solved frame while playing';
}

const TOPIC_FIELDS: [keyof LinkTopics, string][] = [
  ['command', 'Command topic'],
  ['feedback', 'Feedback topic'],
  ['events', 'Event topic'],
];

/** The topics and the command rate; edited while disconnected, saved on change when valid. */
function TopicFields({ disabled }: { disabled: boolean }) {
  const settings = useLinkStore((s) => s.settings);
  const [draft, setDraft] = useState(settings.topics);
  const id = useId();
  const edit = (key: keyof LinkTopics, value: string) => {
    const next = { ...draft, [key]: value };
    setDraft(next);
    if (!topicProblem(value)) updateLinkSettings({ topics: { ...settings.topics, [key]: value } });
  };
  return (
    <details className="link-settings">
      <summary>
        Topics and rate <span className="muted">(saved in this browser)</span>
      </summary>
      <fieldset className="link-row" disabled={disabled}>
        <legend className="visually-hidden">Topics and rate</legend>
        {TOPIC_FIELDS.map(([key, label]) => {
          const problem = topicProblem(draft[key]);
          return (
            <label key={key}>
              {label}
              <input value={draft[key]} onChange={(e) => edit(key, e.target.value)} aria-invalid={!!problem} title={problem ?? undefined} spellCheck={false} />
            </label>
          );
        })}
        <label htmlFor={`${id}-rate`}>Rate</label>
        <select
          id={`${id}-rate`}
          value={settings.rateHz ?? 'every'}
          onChange={(e) => updateLinkSettings({ rateHz: e.target.value === 'every' ? null : Number(e.target.value) })}
        >
          <option value="every">every solved frame (60 Hz)</option>
          {LINK_RATES.map((r) => (
            <option key={r} value={r}>
              {r} Hz
            </option>
          ))}
        </select>
      </fieldset>
    </details>
  );
}

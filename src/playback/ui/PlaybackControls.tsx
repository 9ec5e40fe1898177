// Play / Pause / Stop / Step and the speed, for the top bar's play-controls slot.
import { useEffect } from 'react';
import { selectCanPlay, selectHasRun, usePlaybackStore } from '../../store/playbackStore';
import { PauseIcon, PlayIcon, StepIcon, StopIcon } from './icons';
import './playback.css';

export const SPEEDS = [0.25, 0.5, 1, 2, 4];

export function PlaybackControls() {
  const mode = usePlaybackStore((s) => s.mode);
  const speed = usePlaybackStore((s) => s.speed);
  const send = usePlaybackStore((s) => s.send);
  const ready = usePlaybackStore(selectCanPlay);
  const hasRun = usePlaybackStore(selectHasRun);

  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      // Only from the page itself or the 3D view: a focused button takes Space as a click, and the
      // state canvas uses it for panning.
      const target = e.target as Element | null;
      if (e.code !== 'Space' || (target !== document.body && !target?.closest?.('.simulator'))) return;
      e.preventDefault();
      const now = usePlaybackStore.getState();
      if (selectCanPlay(now)) send({ type: now.mode === 'playing' ? 'pause' : 'play' });
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [send]);

  return (
    <div className="playback-controls" role="toolbar" aria-label="Playback controls" data-mode={mode}>
      {mode === 'playing' ? (
        <button type="button" onClick={() => send({ type: 'pause' })} aria-label="Pause" title="Pause (Space)">
          <PauseIcon />
        </button>
      ) : (
        <button
          type="button"
          onClick={() => send({ type: 'play' })}
          disabled={!ready}
          aria-label={mode === 'paused' ? 'Resume' : 'Play'}
          title={
            mode === 'refused'
              ? 'Not playable: the solver refused this program, or its robot did not load (the message beside the robot or in the status bar says why)'
              : 'Play from Power On (Space)'
          }
        >
          <PlayIcon />
        </button>
      )}
      <button type="button" onClick={() => send({ type: 'stop' })} disabled={!hasRun} aria-label="Stop" title="Stop and go back to previewing the selection">
        <StopIcon />
      </button>
      <button type="button" onClick={() => send({ type: 'step' })} disabled={!ready || mode === 'playing'} aria-label="Step" title="One solver step">
        <StepIcon />
      </button>
      <label className="speed">
        <span>speed</span>
        <select aria-label="Playback speed" value={speed} onChange={(e) => send({ type: 'speed', speed: Number(e.target.value) })}>
          {SPEEDS.map((s) => (
            <option key={s} value={s}>
              {s}×
            </option>
          ))}
        </select>
      </label>
      <span className="playback-mode" data-testid="playback-mode">
        {MODE_TEXT[mode]}
      </span>
    </div>
  );
}

const MODE_TEXT: Record<string, string> = {
  loading: 'loading…',
  refused: 'not playable',
  preview: 'previewing',
  playing: 'playing',
  paused: 'paused',
  ended: 'ended',
};

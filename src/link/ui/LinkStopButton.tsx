// The robot's Stop, in the top bar whenever a link is open: it stops publishing at once, whatever
// panel or tab is showing. Escape does the same while the link is armed (and no field has focus).
import { useEffect } from 'react';
import { isTyping } from '../../ui/isTyping';
import { stopLink } from '../linkController';
import { useLinkStore } from '../linkStore';
import './link.css';

export function LinkStopButton() {
  const phase = useLinkStore((s) => s.status.phase);
  const armed = useLinkStore((s) => s.armed);
  useEffect(() => {
    if (!armed) return;
    const onKey = (e: KeyboardEvent) => {
      if (e.key === 'Escape' && !isTyping(e.target)) stopLink();
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, [armed]);
  if (phase === 'idle') return null;
  return (
    <button
      type="button"
      className="link-stop"
      data-armed={armed}
      onClick={stopLink}
      aria-keyshortcuts="Escape"
      title={armed ? 'Stop publishing to the robot now (Escape)' : 'Nothing is being published to the robot'}
    >
      <span aria-hidden="true">■</span> Stop robot
    </button>
  );
}

// The one notice line (refused edits, saves, imports); it fades after a few seconds.
import { useEffect } from 'react';
import { useUiStore } from '../store/uiStore';

export function Notice() {
  const notice = useUiStore((s) => s.notice);
  const dismiss = useUiStore((s) => s.dismissNotice);
  useEffect(() => {
    if (!notice) return;
    const t = setTimeout(dismiss, notice.tone === 'error' ? 8000 : 4000);
    return () => clearTimeout(t);
  }, [notice, dismiss]);
  if (!notice) return null;
  return (
    <div className={`notice ${notice.tone}`} role={notice.tone === 'error' ? 'alert' : 'status'}>
      <span>{notice.text}</span>
      <button type="button" className="icon-button" aria-label="Dismiss notice" onClick={dismiss}>
        ✕
      </button>
    </div>
  );
}

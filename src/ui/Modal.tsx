// A modal dialog: labelled, focus kept inside (useDialogFocus), Escape closes.
import { useId, useRef, type ReactNode } from 'react';
import { useDialogFocus } from './useDialogFocus';

type Props = { title: string; onClose: () => void; children: ReactNode; wide?: boolean };

export function Modal({ title, onClose, children, wide }: Props) {
  const id = useId();
  const ref = useRef<HTMLDivElement>(null);
  const onKeyDown = useDialogFocus(ref, onClose);
  return (
    <div className="modal-backdrop" onMouseDown={(e) => e.target === e.currentTarget && onClose()}>
      <div ref={ref} className={`modal${wide ? ' wide' : ''}`} role="dialog" tabIndex={-1} aria-modal="true" aria-labelledby={id} onKeyDown={onKeyDown}>
        <header className="modal-header">
          <h2 id={id}>{title}</h2>
          <button type="button" className="modal-close icon-button" aria-label="Close" onClick={onClose}>
            ✕
          </button>
        </header>
        <div className="modal-body">{children}</div>
      </div>
    </div>
  );
}

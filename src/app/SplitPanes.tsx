// Side-by-side panes with draggable (and keyboard-movable) separators; widths persist.
import { Fragment, useCallback, useRef, useState, type ReactNode } from 'react';

type Pane = { id: string; label: string; node: ReactNode; initial: number; min: number };

const KEY = 'brio.paneWidths';

function loadWidths(panes: Pane[]): number[] {
  try {
    const saved = JSON.parse(localStorage.getItem(KEY) ?? 'null');
    if (Array.isArray(saved) && saved.length === panes.length && saved.every((n) => typeof n === 'number' && n > 0)) return saved;
  } catch {
    /* fall back to the defaults */
  }
  return panes.map((p) => p.initial);
}

/** Widths are fractions of the row (flex-grow); the last pane takes what is left. */
export function SplitPanes({ panes }: { panes: Pane[] }) {
  const [widths, setWidths] = useState(() => loadWidths(panes));
  const row = useRef<HTMLDivElement>(null);
  const total = widths.reduce((a, b) => a + b, 0);

  const resize = useCallback(
    (i: number, deltaPx: number) => {
      const width = row.current?.clientWidth ?? 1;
      setWidths((w) => {
        const delta = (deltaPx / width) * total;
        const minA = (panes[i].min / width) * total;
        const minB = (panes[i + 1].min / width) * total;
        const a = Math.max(minA, Math.min(w[i] + delta, w[i] + w[i + 1] - minB));
        const next = [...w];
        next[i + 1] = w[i] + w[i + 1] - a;
        next[i] = a;
        localStorage.setItem(KEY, JSON.stringify(next));
        return next;
      });
    },
    [panes, total],
  );

  const startDrag = (i: number) => (e: React.PointerEvent) => {
    e.preventDefault();
    let last = e.clientX;
    const move = (ev: PointerEvent) => (resize(i, ev.clientX - last), (last = ev.clientX));
    const up = () => (window.removeEventListener('pointermove', move), window.removeEventListener('pointerup', up));
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  };

  return (
    <div className="split-panes" ref={row}>
      {panes.map((p, i) => (
        <Fragment key={p.id}>
          <div className={`pane pane-${p.id}`} style={{ flexGrow: widths[i], minWidth: p.min }}>
            {p.node}
          </div>
          {i < panes.length - 1 && (
            <div
              className="pane-separator"
              role="separator"
              aria-orientation="vertical"
              aria-label={`Resize ${p.label} and ${panes[i + 1].label}`}
              aria-valuenow={Math.round((widths[i] / total) * 100)}
              tabIndex={0}
              onPointerDown={startDrag(i)}
              onKeyDown={(e) => {
                if (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') return;
                e.preventDefault();
                resize(i, e.key === 'ArrowLeft' ? -24 : 24);
              }}
            />
          )}
        </Fragment>
      ))}
    </div>
  );
}

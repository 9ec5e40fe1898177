// URDF text with line numbers, checked live by the solver's parser; the bad line is marked and
// one click away.
import { useMemo, useRef } from 'react';
import type { UrdfVerdict } from './useUrdfValidation';

export function UrdfEditor({ text, onChange, verdict }: { text: string; onChange: (t: string) => void; verdict: UrdfVerdict }) {
  const area = useRef<HTMLTextAreaElement>(null);
  const gutter = useRef<HTMLDivElement>(null);
  const lines = useMemo(() => text.split('\n').length, [text]);
  const badLine = verdict.state === 'invalid' ? (verdict.position?.line ?? null) : null;

  const goToLine = (line: number) => {
    const el = area.current;
    if (!el) return;
    const starts = text
      .split('\n')
      .slice(0, line - 1)
      .reduce((n, l) => n + l.length + 1, 0);
    el.focus();
    el.setSelectionRange(starts, starts + (text.split('\n')[line - 1]?.length ?? 0));
    el.scrollTop = Math.max(0, (line - 5) * 18);
  };

  return (
    <>
      <div className="urdf-editor">
        <div className="urdf-gutter" ref={gutter} aria-hidden="true">
          {Array.from({ length: lines }, (_, i) => (
            <div key={i} className={i + 1 === badLine ? 'bad' : undefined}>
              {i + 1}
            </div>
          ))}
        </div>
        <textarea
          ref={area}
          className="urdf-text"
          aria-label="URDF text"
          spellCheck={false}
          value={text}
          onChange={(e) => onChange(e.target.value)}
          onScroll={(e) => gutter.current && (gutter.current.scrollTop = e.currentTarget.scrollTop)}
        />
      </div>
      <Verdict verdict={verdict} onGoTo={goToLine} />
    </>
  );
}

function Verdict({ verdict, onGoTo }: { verdict: UrdfVerdict; onGoTo: (line: number) => void }) {
  if (verdict.state === 'checking')
    return (
      <div className="urdf-verdict" role="status" aria-label="URDF check">
        Checking…
      </div>
    );
  if (verdict.state === 'valid') {
    const { info, removed } = verdict;
    return (
      <div className="urdf-verdict" role="status" aria-label="URDF check" data-valid="true">
        Valid: “{info.name}”, {info.links.length} links, {info.jointNames.length} movable joints, root {info.rootLink}
        {removed.length > 0 && ` · will remove undeclared ${removed.join(', ')}`}
      </div>
    );
  }
  const { position, message } = verdict;
  return (
    <div className="urdf-verdict bad" role="status" aria-label="URDF check" data-valid="false" data-line={position?.line ?? ''}>
      {message}
      {position && (
        <button type="button" className="secondary" onClick={() => onGoTo(position.line)}>
          Go to line {position.line}
        </button>
      )}
    </div>
  );
}

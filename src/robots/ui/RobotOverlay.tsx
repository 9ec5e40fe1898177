// Over the simulator: a progress bar while a robot loads, the files that failed (by name), what
// was changed on load, and the collision-view toggle.
import { useRobotStore } from '../../store/robotStore';
import './robots.css';

export function RobotOverlay() {
  const loading = useRobotStore((s) => s.loading);
  const meshes = useRobotStore((s) => s.meshes);
  const notices = useRobotStore((s) => s.notices);
  const name = useRobotStore((s) => s.name);
  const showCollision = useRobotStore((s) => s.showCollision);
  const setShowCollision = useRobotStore((s) => s.setShowCollision);
  const presetId = useRobotStore((s) => s.presetId);
  const busy = loading || (meshes.total > 0 && !meshes.done);
  const fraction = meshes.total ? (meshes.loaded + meshes.failed.length) / meshes.total : 0;
  return (
    <>
      <button type="button" className="collision-toggle" aria-pressed={showCollision} onClick={() => setShowCollision(!showCollision)}>
        Collision view
      </button>
      <div
        className="robot-overlay"
        data-testid="robot-overlay"
        data-robot={presetId || 'custom'}
        data-loading={loading}
        data-meshes-total={meshes.total}
        data-meshes-failed={meshes.failed.length}
        data-meshes-done={meshes.done}
      >
        {busy && (
          <div className="robot-progress">
            <span>{loading ? 'Loading robot…' : `Loading ${name} meshes ${meshes.loaded + meshes.failed.length}/${meshes.total}`}</span>
            <div className="bar" role="progressbar" aria-label="Loading robot" aria-valuemin={0} aria-valuemax={100} aria-valuenow={Math.round(fraction * 100)}>
              <div style={{ width: `${Math.round((loading ? 0.05 : fraction) * 100)}%` }} />
            </div>
          </div>
        )}
        {meshes.failed.length > 0 && (
          <div className="robot-warnings" role="status" aria-label="Mesh warnings">
            {meshes.failed.length} mesh{meshes.failed.length === 1 ? '' : 'es'} could not be loaded (shown as red boxes):
            <ul>
              {countedLines(meshes.failed).map(([f, n]) => (
                <li key={f}>{n > 1 ? `${f} (×${n})` : f}</li>
              ))}
            </ul>
          </div>
        )}
        {notices.length > 0 && (
          <div className="robot-warnings notice" role="status" aria-label="Robot notices">
            Loaded with changes:
            <ul>
              {countedLines(notices).map(([text, n]) => (
                <li key={text}>{n > 1 ? `${text} (×${n})` : text}</li>
              ))}
            </ul>
          </div>
        )}
      </div>
    </>
  );
}

/** Each distinct line once, with how often it came (a mesh used by two links fails twice with one message). */
function countedLines(lines: string[]): [string, number][] {
  const counts = new Map<string, number>();
  for (const line of lines) counts.set(line, (counts.get(line) ?? 0) + 1);
  return [...counts];
}

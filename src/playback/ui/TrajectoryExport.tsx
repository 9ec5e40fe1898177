// Download what the robot did in the last run: joint values and base pose per frame, with the
// active state and events, as CSV or JSON.
import { selectDocumentName, useProgramStore } from '../../store/programStore';
import { downloadText, fileStem } from '../download';
import { currentTrajectory, useRecordedFrames } from '../../store/runRecording';
import { trajectoryToCsv, trajectoryToJson } from '../trajectory';

export function TrajectoryExport() {
  const frames = useRecordedFrames((s) => s.frames);
  const save = (kind: 'csv' | 'json') => {
    const t = currentTrajectory();
    if (!t) return;
    const stem = `${fileStem(selectDocumentName(useProgramStore.getState()))}-trajectory`;
    if (kind === 'csv') downloadText(`${stem}.csv`, trajectoryToCsv(t), 'text/csv');
    else downloadText(`${stem}.json`, trajectoryToJson(t), 'application/json');
  };
  return (
    <div className="trajectory-export" role="group" aria-label="Trajectory export">
      <span className="muted">{frames ? `${frames} frames recorded · export` : 'no run recorded yet · export'}</span>
      <button type="button" aria-label="Export CSV" disabled={!frames} onClick={() => save('csv')}>
        CSV
      </button>
      <button type="button" aria-label="Export JSON" disabled={!frames} onClick={() => save('json')}>
        JSON
      </button>
    </div>
  );
}

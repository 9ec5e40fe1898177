// One line: solve time per frame, frame rate, frames solved, mesh loading.
import { useEffect, useState } from 'react';
import { liveStore } from '../store/liveStore';
import { useRobotStore } from '../store/robotStore';

const SAMPLE_MS = 250;

export function StatusBar() {
  const [live, setLive] = useState(() => liveStore.getState());
  const meshes = useRobotStore((s) => s.meshes);
  const info = useRobotStore((s) => s.info);
  useEffect(() => {
    const id = setInterval(() => setLive(liveStore.getState()), SAMPLE_MS);
    return () => clearInterval(id);
  }, []);
  const meshText = meshes.total === 0 ? 'meshes: —' : `meshes: ${meshes.loaded}/${meshes.total}${meshes.failed.length ? `, ${meshes.failed.length} failed` : ''}`;
  return (
    <footer className="status-bar" role="status" aria-label="Solver status" data-testid="status"
      data-frames={live.frame} data-mesh-failures={meshes.failed.length} data-meshes-done={meshes.done}>
      <span>{info ? `${info.name} · ${info.jointNames.length} joints` : 'loading robot…'}</span>
      <span data-testid="solve-ms">solve {live.solveMs.toFixed(2)} ms</span>
      <span>{live.framesPerSecond.toFixed(0)} fps</span>
      <span>{live.frame} frames</span>
      <span>{live.lastState ? `cost ${live.lastState.totalCost.toFixed(3)}` : ''}</span>
      <span className={meshes.failed.length ? 'warn' : ''} title={meshes.failed.join('\n')}>{meshText}</span>
    </footer>
  );
}

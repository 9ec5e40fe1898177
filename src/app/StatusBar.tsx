// One line: the robot, the worker's solve time and loop rate, solved and drawn frames per second,
// frames seen, total cost, mesh loading, and — when it happens — a solve that overran its budget or a playback problem. It stays
// one line: the messages share what is left and end in an ellipsis, the whole text in their title.
import { useEffect, useState } from 'react';
import { WORST_FRAME_WINDOW_MS } from '../playback/worstFrame';
import { drawnPerSecond, liveStore, solvedPerSecond, type LiveState } from '../store/liveStore';
import { usePlaybackStore } from '../store/playbackStore';
import { useRobotStore } from '../store/robotStore';
import { isWorkerLoss } from '../worker/protocol';

const SAMPLE_MS = 250;
/** An overrun stays on the bar this long after the last one. */
const OVERRUN_SHOWN_MS = 2000;

function overrunText(o: NonNullable<LiveState['overrun']>): string {
  const what = o.solveMs > o.budgetMs ? `solve ${o.solveMs.toFixed(1)} ms over the ${o.budgetMs.toFixed(1)} ms budget` : 'the solve loop fell behind';
  return o.droppedSteps ? `${what}: ${o.droppedSteps} step${o.droppedSteps === 1 ? '' : 's'} skipped to keep time` : what;
}

export function StatusBar() {
  const [live, setLive] = useState(() => liveStore.getState());
  const [now, setNow] = useState(() => performance.now());
  const meshes = useRobotStore((s) => s.meshes);
  const info = useRobotStore((s) => s.info);
  const name = useRobotStore((s) => s.name);
  const robotError = useRobotStore((s) => s.error !== null && !isWorkerLoss(s.error.kind));
  const rate = usePlaybackStore((s) => s.rate);
  const problem = usePlaybackStore((s) => s.problem);
  useEffect(() => {
    const id = setInterval(() => {
      setLive(liveStore.getState());
      setNow(performance.now());
    }, SAMPLE_MS);
    return () => clearInterval(id);
  }, []);
  const visuals = useRobotStore((s) => s.visuals);
  const [meshText, meshTitle] =
    visuals === 'primitives'
      ? ['fitted shapes', 'this robot’s meshes may not be shipped (their licence forbids it): it is drawn as shapes fitted to its links']
      : meshes.total === 0
        ? [meshes.done ? 'no meshes' : '', 'the URDF names no mesh files: it is drawn from its boxes, cylinders and spheres']
        : [`meshes: ${meshes.loaded}/${meshes.total}${meshes.failed.length ? `, ${meshes.failed.length} failed` : ''}`, meshes.failed.join('\n')];
  const worst = live.solveTimes.worst(now);
  const overrun = live.overrun && now - live.overrun.at < OVERRUN_SHOWN_MS ? overrunText(live.overrun) : null;
  return (
    <footer
      className="status-bar"
      role="status"
      aria-label="Solver status"
      data-testid="status"
      data-frames={live.frame}
      data-mesh-failures={meshes.failed.length}
      data-meshes-done={meshes.done}
    >
      <span>{info ? `${name || info.name} · ${info.jointNames.length} joints` : robotError ? 'no robot: it could not be loaded' : 'loading robot…'}</span>
      <span data-testid="solve-ms">solve {live.solveMs.toFixed(2)} ms</span>
      <span data-testid="worst-solve" title={`the slowest solve of the last ${WORST_FRAME_WINDOW_MS / 1000} s`}>
        {worst ? `worst ${worst.ms.toFixed(2)} ms` : ''}
      </span>
      <span title="the worker's solver loop rate · solved frames received in the last second · frames the simulator drew in the last second (it draws only when something changes: 0 while the robot stands still)">
        {rate} Hz · <span data-testid="solved-fps">{solvedPerSecond(now)} solved/s</span> · <span data-testid="drawn-fps">{drawnPerSecond(now)} fps drawn</span>
      </span>
      <span>{live.frame} frames</span>
      <span data-testid="total-cost">{live.lastState ? `cost ${live.lastState.totalCost.toFixed(3)}` : ''}</span>
      <span className={meshes.failed.length ? 'warn' : ''} title={meshTitle}>
        {meshText}
      </span>
      {overrun && (
        <span className="overrun" data-testid="overrun" title={overrun}>
          {overrun}
        </span>
      )}
      {problem && (
        <span className="problem" role="alert" data-testid="playback-problem" title={problem.message}>
          {problem.message}
        </span>
      )}
    </footer>
  );
}

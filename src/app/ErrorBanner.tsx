// Shows a robot or solver problem in words, over the simulator: what failed, why, and what stays.
import { isWorkerLoss } from '../worker/protocol';
import { useRobotStore } from '../store/robotStore';

export function ErrorBanner() {
  const error = useRobotStore((s) => s.error);
  const kept = useRobotStore((s) => (s.info ? s.name || s.info.name : null));
  if (!error) return null;
  const solver = isWorkerLoss(error.kind); // the worker's own failure; any other error here is a robot that could not be loaded
  const title = solver ? 'The solver stopped' : error.kind === 'invalidUrdf' ? 'The robot description could not be read' : 'The robot could not be loaded';
  return (
    <div className="error-banner" role="alert" data-testid="solver-error" data-kind={error.kind}>
      <strong>{title}</strong>
      <span>{error.message}</span>
      {!solver && kept && <span className="kept">{kept} stays loaded: choose a robot with the Robot button.</span>}
    </div>
  );
}

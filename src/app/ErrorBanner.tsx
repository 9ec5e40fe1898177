// Shows a robot or solver problem in words, over the simulator.
import { useRobotStore } from '../store/robotStore';

export function ErrorBanner() {
  const error = useRobotStore((s) => s.error);
  if (!error) return null;
  return (
    <div className="error-banner" role="alert" data-testid="solver-error" data-kind={error.kind}>
      <strong>{error.kind === 'invalidUrdf' ? 'The robot description could not be read' : 'The solver reported a problem'}</strong>
      <span>{error.message}</span>
    </div>
  );
}

// Loads the default robot, builds the solver in the worker, and solves the Reach state every frame.
import { useEffect } from 'react';
import { DEFAULT_ROBOT_ID, findPreset, presetUrdfUrl } from '../robots/catalog';
import { REACH_OBJECTIVE, reachObjectives, reachTarget } from '../playback/reachDemo';
import { SolverClient } from '../solver/SolverClient';
import { SolverRequestError } from '../solver/protocol';
import { liveStore, recordSolvedFrame } from '../store/liveStore';
import { useRobotStore } from '../store/robotStore';

async function fetchUrdf(url: string): Promise<string> {
  const res = await fetch(url);
  if (!res.ok) throw new SolverRequestError({ kind: 'invalidUrdf', message: `could not load ${url}: HTTP ${res.status}` });
  return res.text();
}

export function useSolverLoop() {
  useEffect(() => {
    const client = new SolverClient();
    const robot = useRobotStore.getState();
    client.onWorkerError = (e) => robot.setError(e);
    let alive = true;
    let raf = 0;

    (async () => {
      const preset = findPreset(DEFAULT_ROBOT_ID)!;
      try {
        const urdf = await fetchUrdf(presetUrdfUrl(preset));
        const { robot: info } = await client.createSolver({ urdf, objectives: reachObjectives(preset.endEffector) });
        robot.setInfo(info);
        robot.setUrdf(urdf);
        liveStore.setState({ jointNames: info.jointNames });
      } catch (e) {
        const err = e instanceof SolverRequestError ? { kind: e.kind, message: e.message } : { kind: 'invalidInput' as const, message: String(e) };
        robot.setError(err);
        return;
      }
      const t0 = performance.now();
      const tick = async () => {
        if (!alive) return;
        const time = (performance.now() - t0) / 1000;
        const target = reachTarget(time);
        try {
          const solved = await client.solve({ time, goals: { [REACH_OBJECTIVE]: { type: 'Translation', value: target } } });
          if (solved && alive) recordSolvedFrame(solved.state, solved.solveMs, target, performance.now());
        } catch (e) {
          if (e instanceof SolverRequestError) robot.setError({ kind: e.kind, message: e.message });
        }
        raf = requestAnimationFrame(tick);
      };
      raf = requestAnimationFrame(tick);
    })();

    return () => {
      alive = false;
      cancelAnimationFrame(raf);
      client.dispose();
    };
  }, []);
}

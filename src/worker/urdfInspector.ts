// The browser's way to ask the solver's own parser about a URDF, and its collision model about a
// robot's start pose: one worker for the whole page, separate from the solving worker so checks
// never wait behind a frame.
import { SolverClient } from './SolverClient';
import { takeInspectorWorker } from './workerPool';
import type { RobotInfo, SolverConfig, SolverState } from '../solver/types';

let client: SolverClient | null = null;

export function inspectUrdf(urdf: string): Promise<RobotInfo> {
  client ??= new SolverClient(takeInspectorWorker);
  return client.inspectUrdf(urdf);
}

/** The solver's proximity report for `config`'s robot at its start pose (null if a newer check replaced it). */
export function startPoseProximity(config: SolverConfig): Promise<SolverState['proximity'] | null> {
  client ??= new SolverClient(takeInspectorWorker);
  return client.measureProximity(config);
}

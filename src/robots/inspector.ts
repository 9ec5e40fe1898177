// The browser's way to ask the solver's own parser about a URDF: one worker for the whole page,
// separate from the solving worker so validation never waits behind a frame.
import { inspectorWorker, SolverClient } from '../solver/SolverClient';
import type { RobotInfo } from '../solver/types';

let client: SolverClient | null = null;

export function inspectUrdf(urdf: string): Promise<RobotInfo> {
  client ??= new SolverClient(inspectorWorker);
  return client.inspectUrdf(urdf);
}

export async function fetchBytes(url: string): Promise<ArrayBuffer> {
  const res = await fetch(url);
  if (!res.ok) throw new Error(`HTTP ${res.status}`);
  return res.arrayBuffer();
}

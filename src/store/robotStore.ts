// Which robot is loaded, what the solver says about it, and how its meshes are doing.
import { create } from 'zustand';
import type { SolverErrorData } from '../solver/protocol';
import type { RobotInfo } from '../solver/types';

export type MeshReport = { total: number; loaded: number; failed: string[]; done: boolean };

export type RobotStoreState = {
  presetId: string;
  urdf: string | null;
  info: RobotInfo | null;
  /** A problem loading the robot or building the solver, shown to the user. */
  error: SolverErrorData | null;
  meshes: MeshReport;
  setUrdf: (urdf: string) => void;
  setInfo: (info: RobotInfo) => void;
  setError: (error: SolverErrorData | null) => void;
  setMeshes: (meshes: MeshReport) => void;
};

export const useRobotStore = create<RobotStoreState>()((set) => ({
  presetId: 'panda',
  urdf: null,
  info: null,
  error: null,
  meshes: { total: 0, loaded: 0, failed: [], done: false },
  setUrdf: (urdf) => set({ urdf }),
  setInfo: (info) => set({ info, error: null }),
  setError: (error) => set({ error }),
  setMeshes: (meshes) => set({ meshes }),
}));

export const selectMeshSummary = (s: RobotStoreState) => s.meshes;

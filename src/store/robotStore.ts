// Which robot is loaded, what the solver says about it, how its meshes are doing, and its
// generated collision shapes. Filled by `useRobotLoader` (src/app/); a failed load sets `error`
// and leaves the loaded robot as it was.
import { create } from 'zustand';
import type { LoadedRobot } from '../robots/loadRobot';
import type { MeshResolver } from '../robots/meshUri';
import type { TextPosition } from '../robots/textPosition';
import type { SolverErrorData } from '../worker/protocol';
import type { RobotInfo, ShapeSpec } from '../solver/types';
import type { ProgramRobot } from '../program/types';

export type MeshReport = { total: number; loaded: number; failed: string[]; done: boolean };

export type RobotStoreState = {
  /** The preset loaded ('' for a user URDF). */
  presetId: string;
  source: ProgramRobot | null;
  name: string;
  urdf: string | null;
  info: RobotInfo | null;
  endEffector: string;
  resolveMesh: MeshResolver | null;
  visuals: 'meshes' | 'primitives';
  /** Collision shapes beyond the URDF's own primitives, for `SolverConfig.shapes`. */
  linkShapes: ShapeSpec[];
  /** Loaded, but not as written (e.g. a collision mesh replaced by fitted shapes). */
  notices: string[];
  /** A robot is being fetched and checked. */
  loading: boolean;
  /** A problem loading the robot or building the solver, shown to the user. */
  error: SolverErrorData | null;
  /** Where in the URDF text `error` points, when known. */
  errorPosition: TextPosition | null;
  meshes: MeshReport;
  /** Mesh files loaded with a user URDF (path → object URL); kept for the session only. */
  userFiles: Map<string, string>;
  /** The simulator shows the collision model over the visuals. */
  showCollision: boolean;
  setUrdf: (urdf: string) => void;
  setInfo: (info: RobotInfo) => void;
  setError: (error: SolverErrorData | null, position?: TextPosition | null) => void;
  setMeshes: (meshes: MeshReport) => void;
  setLoading: (loading: boolean) => void;
  setLoaded: (robot: LoadedRobot) => void;
  setUserFiles: (files: Map<string, string>) => void;
  setShowCollision: (show: boolean) => void;
};

const NO_MESHES: MeshReport = { total: 0, loaded: 0, failed: [], done: false };

export const useRobotStore = create<RobotStoreState>()((set) => ({
  presetId: 'panda',
  source: null,
  name: '',
  urdf: null,
  info: null,
  endEffector: '',
  resolveMesh: null,
  visuals: 'meshes',
  linkShapes: [],
  notices: [],
  loading: false,
  error: null,
  errorPosition: null,
  meshes: NO_MESHES,
  userFiles: new Map(),
  showCollision: false,
  setUrdf: (urdf) => set({ urdf }),
  setInfo: (info) => set({ info, error: null, errorPosition: null }),
  setError: (error, position = null) => set({ error, errorPosition: error ? position : null }),
  setMeshes: (meshes) => set({ meshes }),
  setLoading: (loading) => set({ loading }),
  setLoaded: (r) =>
    set({
      presetId: r.presetId ?? '',
      source: r.source,
      name: r.name,
      urdf: r.urdf,
      info: r.info,
      endEffector: r.endEffector,
      resolveMesh: r.resolveMesh,
      visuals: r.visuals,
      linkShapes: r.linkShapes,
      notices: r.notices,
      loading: false,
      error: null,
      errorPosition: null,
      meshes: NO_MESHES,
    }),
  setUserFiles: (userFiles) => set({ userFiles }),
  setShowCollision: (showCollision) => set({ showCollision }),
}));

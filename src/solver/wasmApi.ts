// The part of the generated `brio_wasm.js` module that our code calls: the worker, the Node runner
// and the tests all type the loaded package with it.
import type { RobotInfo, SolveInput, SolverConfig, SolverState } from './types';

export type WasmApi = {
  Solver: new (config: SolverConfig) => WasmSolver;
  inspectUrdf: (urdf: string) => RobotInfo;
  version: () => string;
};
export type WasmSolver = {
  solve: (input: SolveInput) => SolverState;
  /** `solve`, writing into `state` (a State this solver returned) in place; see brio-wasm's `solveInto`. */
  solveInto: (input: SolveInput, state: SolverState | null) => SolverState;
  robotInfo: () => RobotInfo;
  objectiveNames: () => string[];
  free: () => void;
};

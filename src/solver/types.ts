// The solver's boundary types, in one module for the app, the worker, the Node runner and the tests.
// They are generated from the Rust types (tsify derives in brio-core, emitted into the wasm
// package's `brio_wasm.d.ts` by the wasm build, `node scripts/setup.mjs --only wasm`) and only
// re-exported here; what this file adds is TypeScript-only: tuple names, unions derived from the
// generated types and the package's API as the callers use it.
// Units: metres, radians, seconds. Quaternions [x, y, z, w]. Robot base frame, Z up.
import type * as BrioWasm from '../../solver-wasm/pkg/brio_wasm.js';
import type { Goal, ObjectiveKind } from '../../solver-wasm/pkg/brio_wasm.js';

export type {
  CollisionPair,
  CollisionSettings,
  Goal,
  JointInfo,
  JointKind,
  Limits,
  LinkFrame,
  ObjectiveKind,
  ObjectiveSpec,
  PairExclusion,
  RobotInfo,
  RootBound,
  RootBounds,
  ShapeSpec,
  ShapeUpdate,
  SolveInput,
  SolveOptions,
  SolverConfig,
  State as SolverState,
  Transform,
} from '../../solver-wasm/pkg/brio_wasm.js';

/** The wasm package as the worker, the headless runner and the tests call it. */
export type WasmApi = Pick<typeof BrioWasm, 'Solver' | 'inspectUrdf' | 'limits' | 'objectiveKinds' | 'version' | 'warmUp'>;
/** One solver of the package: `new api.Solver(config)`. */
export type Solver = BrioWasm.Solver;

export type Vec3 = [number, number, number];
export type Quat = [number, number, number, number];

export type GoalType = Goal['type'];
export type ObjectiveKindName = ObjectiveKind['kind'];

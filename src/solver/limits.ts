// The solver's input limits, mirrored from `solver-wasm/crates/brio-core/src/limits.rs` (the one
// source; its generated `Limits` type keeps the keys in step, `tests/solverLimits.test.ts` the values
// against the wasm build's `limits()`). The program schema takes its bounds from here, at import
// time (before any wasm is loaded), so every file the schema accepts can play.
import type { Limits } from './types';

export const SOLVER_LIMITS = {
  maxUrdfBytes: 4 * 1024 * 1024,
  maxXmlDepth: 32,
  maxLinks: 1000,
  maxJoints: 1000,
  maxObjectives: 10_000,
  maxShapes: 1000,
  maxShapeUpdates: 1000,
  maxHullPoints: 10_000,
  maxNameChars: 256,
  maxCoordinate: 1e4,
  maxJointLimit: 1e4,
  maxMimicMultiplier: 1e3,
  maxMass: 1e6,
  maxTime: 1e9,
  maxWeight: 1e6,
  maxFrequency: 1e3,
  maxIterations: 10_000,
  maxRetries: 100,
} as const satisfies Limits;

// What the solver is asked to do at one instant: every objective's weight and the goals. A blend
// moves from a snapshot of those targets to a state's over `duration` seconds of playback time.
import type { CompiledState } from '../program/types';
import type { Goal } from '../solver/types';
import { interpolateGoal, lerp, smoothstep } from './interpolate';

export type Targets = { weights: Record<string, number>; goals: Record<string, Goal> };

export type Blend = {
  from: Targets;
  toStateId: string;
  /** Playback time the transition fired. */
  start: number;
  duration: number;
};

export const stateTargets = (state: CompiledState): Targets => ({ weights: state.weights, goals: state.goals });

/** Blend progress at `time`: 0 at the start, 1 from `start + duration` on (and at once for duration 0). */
export function blendProgress(blend: Pick<Blend, 'start' | 'duration'>, time: number): number {
  if (blend.duration <= 0) return 1;
  return Math.min(1, Math.max(0, (time - blend.start) / blend.duration));
}

/**
 * Mixes two sets of targets. Weights cross-fade (an objective missing on one side counts as weight 0,
 * so leaving properties fade out and new ones fade in); goals present on both sides interpolate; a
 * goal present on one side only is kept as it is while its weight fades. `alpha` is eased with
 * smoothstep, so 0 and 1 give exactly `from` and `to`.
 */
export function mixTargets(from: Targets, to: Targets, rawAlpha: number): Targets {
  const alpha = smoothstep(rawAlpha);
  if (alpha >= 1) return to;
  const weights: Record<string, number> = {};
  for (const name of new Set([...Object.keys(from.weights), ...Object.keys(to.weights)])) {
    weights[name] = lerp(from.weights[name] ?? 0, to.weights[name] ?? 0, alpha);
  }
  const goals: Record<string, Goal> = { ...from.goals };
  for (const [name, goal] of Object.entries(to.goals)) {
    const previous = from.goals[name];
    goals[name] = previous ? interpolateGoal(previous, goal, alpha) : goal;
  }
  return { weights, goals };
}

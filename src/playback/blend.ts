// What the solver is asked to do at one instant: every objective's weight and the goals. A blend
// moves from a snapshot of those targets to a state's over `duration` seconds of playback time.
import type { CompiledState } from '../program/types';
import type { Goal } from '../solver/types';
import { interpolateGoal, lerp, smoothstep } from './interpolate';

export type Targets = { weights: Record<string, number>; goals: Record<string, Goal> };

/** [objective in the next state, objective in the previous state] doing the same thing (see `sharedPairs`). */
export type Pair = [to: string, from: string];

export type Blend = {
  from: Targets;
  pairs: Pair[];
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
 * Properties are objectives with their own ids, so "the same property in both states" means two
 * objectives with the same behaviour and parameters (kind, link or joint, frequency…). Pairs each
 * goal-carrying objective active in `to` with the first unpaired one active in `from` that has the
 * same `identity`. During the blend both get the interpolated goal, so the goal slides from one
 * state's value to the other's while the weights cross-fade.
 */
export function sharedPairs(from: Targets, to: Targets, identity: (name: string) => string | undefined): Pair[] {
  const pairs: Pair[] = [];
  const used = new Set<string>();
  const candidates = Object.keys(from.goals).filter((n) => (from.weights[n] ?? 0) > 0);
  for (const name of Object.keys(to.goals)) {
    if (!((to.weights[name] ?? 0) > 0)) continue;
    const key = identity(name);
    if (key === undefined) continue;
    if (candidates.includes(name)) continue; // the same objective on both sides interpolates by itself
    const match = candidates.find((c) => c !== name && !used.has(c) && !(c in to.goals && (to.weights[c] ?? 0) > 0) && identity(c) === key);
    if (match) {
      used.add(match);
      pairs.push([name, match]);
    }
  }
  return pairs;
}

/**
 * Mixes two sets of targets. Weights cross-fade (an objective missing on one side counts as weight 0,
 * so leaving properties fade out and new ones fade in); goals present on both sides interpolate; a
 * goal present on one side only is kept as it is while its weight fades. `alpha` is eased with
 * smoothstep, so 0 and 1 give exactly `from` and `to`.
 */
export function mixTargets(from: Targets, to: Targets, rawAlpha: number, pairs: Pair[] = []): Targets {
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
  for (const [toName, fromName] of pairs) {
    const previous = from.goals[fromName];
    const next = to.goals[toName];
    if (!previous || !next) continue;
    const shared = interpolateGoal(previous, next, alpha);
    goals[toName] = shared;
    goals[fromName] = shared;
  }
  return { weights, goals };
}

// The weight rule: how the order of a state's items and the priority of its groups become weights.
import type { Priority, StateItem } from './types';

/** The weight of the first item of a state. */
export const BASE_WEIGHT = 50;

/** Group priority multipliers (the reference's values). */
export const PRIORITY_FACTOR: Record<Priority, number> = { low: 0.5, standard: 1, high: 5, critical: 50 };

/** Position decay: the item at 0-based position i of n gets e^(−i/n) (1 for the first, > 1/e for the last). */
export function positionFactor(i: number, n: number): number {
  return n <= 1 ? 1 : Math.exp(-i / n);
}

/**
 * The inferred weight of every property of a state, by property id.
 *
 * The reference rule: the top-level item at 0-based position i of N gets 50·e^(−i/N); inside a
 * group, the child at position j of M gets priority·50·e^(−j/M) (Low 0.5, Standard 1, High 5,
 * Critical 50).
 *
 * Ours improves it in one way: **a group's own position counts**. A child of a group at top-level
 * position i of N gets 50·e^(−i/N) · priority · e^(−j/M). In the reference, moving a group up or
 * down the list changed nothing, which contradicts "earlier weighs more"; here a group weighs like
 * a property at its place, scaled by its priority, and the order inside the group still decays.
 * A group at the top gets exactly the reference's weights.
 *
 * Muted items keep their place (so muting one property never changes the others' weights) and get
 * weight 0; a muted group mutes its children. A `weightOverride` (≥ 0) replaces the inferred weight
 * of an unmuted property.
 */
export function inferWeights(items: StateItem[]): Record<string, number> {
  const out: Record<string, number> = {};
  const n = items.length;
  items.forEach((item, i) => {
    const base = BASE_WEIGHT * positionFactor(i, n);
    if (item.type === 'property') {
      out[item.id] = item.muted ? 0 : (item.weightOverride ?? base);
      return;
    }
    const m = item.items.length;
    item.items.forEach((child, j) => {
      const inferred = base * PRIORITY_FACTOR[item.priority] * positionFactor(j, m);
      out[child.id] = item.muted || child.muted ? 0 : (child.weightOverride ?? inferred);
    });
  });
  return out;
}

/** The weight a property would get without its override or mute (what the editor shows beside it). */
export function inferredWeightsIgnoringOverrides(items: StateItem[]): Record<string, number> {
  const bare = items.map((item): StateItem =>
    item.type === 'property'
      ? { ...item, muted: false, weightOverride: null }
      : { ...item, muted: false, items: item.items.map((c) => ({ ...c, muted: false, weightOverride: null })) },
  );
  return inferWeights(bare);
}

/** A weight as shown (canvas rows, inspector, cost plot): one decimal, none from 100 up. */
export const formatWeight = (w: number) => (Math.round(w * 10) / 10 >= 100 ? w.toFixed(0) : w.toFixed(1));

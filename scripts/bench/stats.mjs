// Summary statistics of per-frame timings and tracking errors.
import { WARMUP } from './scenarios.mjs';

export function quantile(values, q) {
  const v = values.filter(Number.isFinite).sort((a, b) => a - b);
  if (v.length === 0) return NaN;
  return v[Math.min(v.length - 1, Math.floor(q * v.length))];
}

/** Median distance (mm) between the end effector and the target after the warm-up. */
export function trackingErrorMm(frames, positions) {
  if (frames.some((f) => !f.target)) return NaN; // rows without a tracking target
  const errors = frames.slice(WARMUP).map((f, i) => {
    const p = positions[i + WARMUP];
    return Math.hypot(p[0] - f.target[0], p[1] - f.target[1], p[2] - f.target[2]) * 1000;
  });
  return quantile(errors, 0.5);
}

/** Frames with a negative robot–box distance, and the smallest distance seen (m). */
export function clearance(minBoxDistance) {
  const d = minBoxDistance.filter((x) => x !== null && Number.isFinite(x));
  return { penetrations: d.filter((x) => x < 0).length, minClearance: d.length ? Math.min(...d) : null };
}

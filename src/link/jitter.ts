// How steady a stream of publishes was: each interval's distance from the period, as percentiles.

export type JitterReport = {
  /** Publishes counted. */
  count: number;
  /** Publishes per second over the whole span. */
  rate: number;
  /** |interval − period| in ms: median, 99th percentile, largest. */
  p50Ms: number;
  p99Ms: number;
  maxMs: number;
};

/** The q-quantile (0..1) of sorted values, nearest rank. */
export function quantile(sorted: readonly number[], q: number): number {
  if (!sorted.length) return NaN;
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1))];
}

/** Jitter of publish times `times` (ms, ascending) against `periodMs`; null with fewer than 3. */
export function intervalJitter(times: readonly number[], periodMs: number): JitterReport | null {
  if (times.length < 3) return null;
  const dev: number[] = [];
  for (let i = 1; i < times.length; i++) dev.push(Math.abs(times[i] - times[i - 1] - periodMs));
  dev.sort((a, b) => a - b);
  const span = (times.at(-1)! - times[0]) / 1000;
  return { count: times.length, rate: (times.length - 1) / span, p50Ms: quantile(dev, 0.5), p99Ms: quantile(dev, 0.99), maxMs: dev.at(-1)! };
}

export const formatJitter = (j: JitterReport) =>
  `${j.count} published at ${j.rate.toFixed(2)}/s, interval jitter p50 ${j.p50Ms.toFixed(2)} ms, p99 ${j.p99Ms.toFixed(2)} ms, max ${j.maxMs.toFixed(2)} ms`;

// The robot's side of the joint plot: its measured joint values as dashed lines over the commanded
// ones, and each joint's error (commanded − measured, latest sample), while feedback arrives.
import { seriesColor } from './palette';
import { liveStore } from '../store/liveStore';
import { feedbackStore } from '../link/linkStore';

/** Draws the feedback history on the plot's axes (`x` from time, `y` from value). */
export function drawFeedback(ctx: CanvasRenderingContext2D, x: (t: number) => number, y: (v: number) => number, tStart: number) {
  const h = feedbackStore.getState().history;
  if (h.size < 2 || h.width !== liveStore.getState().jointNames.length) return;
  ctx.save();
  ctx.setLineDash([4, 3]);
  ctx.lineWidth = 1;
  for (let j = 0; j < h.width; j++) {
    ctx.strokeStyle = seriesColor(j);
    ctx.beginPath();
    let pen = false;
    for (let k = 0; k < h.size; k++) {
      const t = h.time(k);
      const v = h.value(j, k);
      if (t < tStart || !Number.isFinite(v)) {
        pen = false;
        continue;
      }
      if (pen) ctx.lineTo(x(t), y(v));
      else ctx.moveTo(x(t), y(v));
      pen = true;
    }
    ctx.stroke();
  }
  ctx.restore();
}

/** Per joint (liveStore.jointNames order), commanded − measured now, or null where the robot reports no such joint / no feedback. */
export function jointErrors(): (number | null)[] | null {
  const fb = feedbackStore.getState();
  if (fb.frame === 0) return null;
  const { jointNames, jointValues } = liveStore.getState();
  return jointNames.map((n, i) => {
    const measured = fb.positions.get(n);
    return measured === undefined ? null : jointValues[i] - measured;
  });
}

/** An error for the legend: "Δ0.012" (rad or m), "Δ—" when the robot has no such joint. */
export const formatError = (e: number | null) => (e === null ? 'Δ—' : `Δ${(Math.abs(e) < 0.0005 ? 0 : e).toFixed(3)}`);

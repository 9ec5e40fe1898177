// Joint values over the last seconds, one line per joint, on a shared radian axis; with a robot
// link, the robot's measured values dashed and each joint's error in the legend.
import { useState } from 'react';
import { drawFeedback, formatError, jointErrors } from './feedbackPlot';
import type { FrameHistory } from '../store/frameHistory';
import { HISTORY_SECONDS, liveStore } from '../store/liveStore';
import { seriesColor } from './palette';
import { useCanvasPainter } from './useCanvasPainter';

const PAD = { left: 30, right: 6, top: 6, bottom: 14 };
/** An axis value with two decimals; a tiny negative one reads 0.00, not -0.00. */
const axisLabel = (v: number) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2);

/**
 * One joint's line. The plot's hot loops are small functions of their own (this, FrameHistory.range):
 * inline in the painter they ran unoptimised, boxing every number they read, a megabyte of garbage
 * a second (it set the pace of the page's major GCs).
 */
function strokeSeries(ctx: CanvasRenderingContext2D, joints: FrameHistory, j: number, x: (t: number) => number, y: (v: number) => number) {
  ctx.beginPath();
  ctx.moveTo(x(joints.time(0)), y(joints.value(j, 0)));
  for (let k = 1; k < joints.size; k++) ctx.lineTo(x(joints.time(k)), y(joints.value(j, k)));
  ctx.stroke();
}

export function JointPlot() {
  const [names, setNames] = useState<string[]>([]);
  const [errors, setErrors] = useState<string[] | null>(null);
  const ref = useCanvasPainter((ctx, w, h) => {
    const { joints, jointNames } = liveStore.getState();
    if (jointNames.join() !== names.join()) setNames(jointNames);
    const errs = jointErrors()?.map(formatError) ?? null;
    if (errs?.join() !== errors?.join()) setErrors(errs);
    const n = joints.size;
    if (n < 2) return;
    const tEnd = joints.latestTime();
    const tStart = tEnd - HISTORY_SECONDS;
    let [lo, hi] = joints.range();
    if (hi - lo < 0.1) [lo, hi] = [(lo + hi) / 2 - 0.05, (lo + hi) / 2 + 0.05];
    const x = (t: number) => PAD.left + ((t - tStart) / HISTORY_SECONDS) * (w - PAD.left - PAD.right);
    const y = (v: number) => PAD.top + (1 - (v - lo) / (hi - lo)) * (h - PAD.top - PAD.bottom);
    ctx.font = '10px system-ui';
    ctx.fillStyle = '#9ca3af';
    ctx.strokeStyle = '#2d3748';
    ctx.lineWidth = 1;
    for (const v of [lo, (lo + hi) / 2, hi]) {
      ctx.beginPath();
      ctx.moveTo(PAD.left, y(v));
      ctx.lineTo(w - PAD.right, y(v));
      ctx.stroke();
      ctx.fillText(axisLabel(v), 2, y(v) + 3);
    }
    ctx.fillText(`last ${HISTORY_SECONDS} s · rad`, PAD.left, h - 3);
    ctx.lineWidth = 1.5;
    for (let j = 0; j < joints.width; j++) {
      ctx.strokeStyle = seriesColor(j);
      strokeSeries(ctx, joints, j, x, y);
    }
    drawFeedback(ctx, x, y, tStart);
  });
  return (
    <figure className="plot" aria-label="Joint values over time" style={{ margin: 0 }}>
      <h3>Joints</h3>
      <canvas ref={ref} role="img" aria-label={`Joint values of ${names.length} joints over the last ${HISTORY_SECONDS} seconds`} />
      <div className="legend">
        {names.map((n, i) => (
          <span key={n}>
            <i style={{ background: seriesColor(i) }} />
            {n}
            {errors && (
              <span className="joint-error" title="commanded − measured on the robot">
                {' '}
                {errors[i]}
              </span>
            )}
          </span>
        ))}
      </div>
    </figure>
  );
}

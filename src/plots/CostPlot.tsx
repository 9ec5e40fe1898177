// Per-property costs of what the solver is doing now (objectives with a weight > 0), as bars:
// a designer sees which property pulls hardest and which is satisfied.
import { findItem } from '../program/itemEdits';
import { formatWeight } from '../program/weights';
import { liveStore } from '../store/liveStore';
import { useProgramStore } from '../store/programStore';
import { seriesColor } from './palette';
import { useCanvasPainter } from './useCanvasPainter';

const BASELINE_NAMES: Record<string, string> = {
  __baseline_joint_limits: 'joint limits (always on)',
  __baseline_smoothness: 'smoothness (always on)',
  __baseline_collision: 'collision avoidance (always on)',
};
const ROW = 15;

/** Costs span many orders of magnitude: small ones in exponent form rather than a row of zeros. */
export const formatCost = (c: number) => (c === 0 ? '0' : Math.abs(c) < 0.001 ? c.toExponential(1) : c.toFixed(3));

/** `text`, cut to an ellipsis where it would run wider than `width` px (into its bar). */
function fitted(ctx: CanvasRenderingContext2D, text: string, width: number): string {
  if (ctx.measureText(text).width <= width) return text;
  let n = text.length;
  while (n > 1 && ctx.measureText(`${text.slice(0, n)}…`).width > width) n--;
  return `${text.slice(0, n)}…`;
}

export function CostPlot() {
  const ref = useCanvasPainter((ctx, w, h) => {
    const state = liveStore.getState().lastState;
    if (!state) return;
    const program = useProgramStore.getState().program;
    const label = (name: string) => {
      if (BASELINE_NAMES[name]) return BASELINE_NAMES[name];
      const found = findItem(program, name);
      return found ? `${found.item.name} · ${found.state.name}` : name;
    };
    const rows = state.costs.filter((c) => c.weight > 0).sort((a, b) => Math.abs(b.cost) - Math.abs(a.cost) || b.weight - a.weight);
    const max = Math.max(1e-9, ...rows.map((r) => Math.abs(r.cost)));
    const labelW = Math.min(190, w * 0.5);
    ctx.font = '11px system-ui';
    rows.slice(0, Math.floor(h / ROW)).forEach((r, i) => {
      const y = i * ROW;
      ctx.fillStyle = '#cbd5e1';
      ctx.fillText(fitted(ctx, label(r.name), labelW - 8), 2, y + 11);
      const barW = ((w - labelW - 60) * Math.abs(r.cost)) / max;
      ctx.fillStyle = seriesColor(i);
      ctx.fillRect(labelW, y + 3, Math.max(1, barW), ROW - 5);
      ctx.fillStyle = '#9ca3af';
      ctx.fillText(`${formatCost(r.cost)} (w ${formatWeight(r.weight)})`, labelW + barW + 4, y + 11);
    });
  });
  return (
    <figure className="plot" aria-label="Costs of the active properties" style={{ margin: 0 }}>
      <h3>Costs now</h3>
      <canvas ref={ref} role="img" aria-label="Cost of each weighted property, largest first" />
    </figure>
  );
}

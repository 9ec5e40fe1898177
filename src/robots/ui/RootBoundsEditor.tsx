// The program's root bounds: base x, y, z (m) and roll, pitch, yaw (shown in degrees), each value ± delta.
import { useState } from 'react';
import { formatNumber } from '../../ui/NumberField';
import { DEG } from '../../program/rotation';
import type { RootBound } from '../../solver/types';

type Bounds = [RootBound, RootBound, RootBound, RootBound, RootBound, RootBound];
const AXES = ['x', 'y', 'z', 'roll', 'pitch', 'yaw'] as const;
const isAngle = (i: number) => i >= 3;
const toShown = (v: number, i: number) => (isAngle(i) ? v / DEG : v);
const fromShown = (v: number, i: number) => (isAngle(i) ? v * DEG : v);

export function RootBoundsEditor({ bounds, onChange }: { bounds: Bounds; onChange: (b: Bounds) => void }) {
  const [drafts, setDrafts] = useState<Record<string, string>>({});
  const [error, setError] = useState<string | null>(null);

  const edit = (i: number, field: 'value' | 'delta', text: string) => {
    const key = `${i}.${field}`;
    setDrafts((d) => ({ ...d, [key]: text }));
    const n = Number(text);
    if (text.trim() === '' || !Number.isFinite(n)) return setError(`${AXES[i]} ${field}: '${text}' is not a number`);
    if (field === 'delta' && n < 0) return setError(`${AXES[i]} delta must be 0 or more (it is how far the base may move either way)`);
    if (Math.abs(n) > (isAngle(i) ? 360 : 100)) return setError(`${AXES[i]} ${field}: ${n} is out of range (at most ${isAngle(i) ? '360°' : '100 m'})`);
    setError(null);
    setDrafts((d) => {
      const { [key]: _, ...rest } = d;
      return rest;
    });
    const next = bounds.map((b) => ({ ...b })) as Bounds;
    next[i][field] = fromShown(n, i);
    onChange(next);
  };

  return (
    <div>
      <p className="robot-section-title">Root bounds</p>
      <div className="root-bounds" role="group" aria-label="Root bounds">
        {AXES.map((axis, i) => (
          <RootBoundRow key={axis} axis={axis} unit={isAngle(i) ? '°' : 'm'} drafts={drafts} index={i} bound={bounds[i]} onEdit={edit} />
        ))}
      </div>
      {error && (
        <div className="root-bounds-error" role="alert">
          {error}
        </div>
      )}
    </div>
  );
}

function RootBoundRow(props: {
  axis: string;
  unit: string;
  index: number;
  bound: RootBound;
  drafts: Record<string, string>;
  onEdit: (i: number, field: 'value' | 'delta', text: string) => void;
}) {
  const { axis, unit, index, bound, drafts, onEdit } = props;
  const shown = (field: 'value' | 'delta') => drafts[`${index}.${field}`] ?? formatNumber(toShown(bound[field], index));
  return (
    <>
      <label htmlFor={`rb-${axis}`}>{axis}</label>
      <input
        id={`rb-${axis}`}
        aria-label={`${axis} value`}
        inputMode="decimal"
        value={shown('value')}
        aria-invalid={drafts[`${index}.value`] !== undefined}
        onChange={(e) => onEdit(index, 'value', e.target.value)}
      />
      <span className="unit">±</span>
      <input
        aria-label={`${axis} delta`}
        inputMode="decimal"
        value={shown('delta')}
        aria-invalid={drafts[`${index}.delta`] !== undefined}
        onChange={(e) => onEdit(index, 'delta', e.target.value)}
      />
      <span className="unit">{unit}</span>
    </>
  );
}

// Three labelled numbers (x, y, z or roll, pitch, yaw) edited as one value. The unit is said once,
// in the legend, so each of the three narrow inputs keeps its whole width for the number.
import type { Vec3 } from '../solver/types';
import { NumberField, type NumberRule } from '../ui/NumberField';

type Props = {
  label: string;
  value: Vec3;
  axes?: [string, string, string];
  unit?: string;
  scale?: number;
  step?: number;
  rule?: NumberRule;
  onCommit: (value: Vec3) => void;
};

export function VectorField({ label, value, axes = ['x', 'y', 'z'], unit, scale, step, rule, onCommit }: Props) {
  return (
    <fieldset className="vector-field">
      <legend>
        {label}
        {unit && (
          <span className="unit" aria-hidden="true">
            {' '}
            · {unit}
          </span>
        )}
      </legend>
      {axes.map((axis, i) => (
        <NumberField
          key={axis}
          label={`${label} ${axis}`}
          shortLabel={axis}
          value={value[i]}
          scale={scale}
          step={step}
          rule={rule}
          onCommit={(v) => onCommit(value.map((old, j) => (j === i ? v : old)) as Vec3)}
        />
      ))}
    </fieldset>
  );
}

// A number input with a unit. Shows `value × scale` (e.g. radians as degrees), keeps what the user
// typed while it is invalid (flagged in place, never committed), and commits valid values at once.
import { useId, useState } from 'react';

export type NumberRule = { min?: number; max?: number; minExclusive?: boolean };

type Props = {
  label: string;
  /** Shown instead of `label` (which stays the accessible name), e.g. just the axis. */
  shortLabel?: string;
  value: number;
  unit?: string;
  /** Displayed = stored × scale. */
  scale?: number;
  step?: number;
  rule?: NumberRule;
  onCommit: (value: number) => void;
};

export function checkNumber(text: string, rule: NumberRule = {}): { value: number } | { error: string } {
  if (text.trim() === '') return { error: 'enter a number' };
  const value = Number(text);
  if (!Number.isFinite(value)) return { error: 'not a number' };
  if (rule.min !== undefined && (rule.minExclusive ? value <= rule.min : value < rule.min))
    return { error: rule.minExclusive ? `must be more than ${rule.min}` : `must be at least ${rule.min}` };
  if (rule.max !== undefined && value > rule.max) return { error: `must be at most ${rule.max}` };
  return { value };
}

/** A number as an editable text: at most `decimals` decimals, no trailing zeros (0.02, not 0.0200). */
export const formatNumber = (v: number, decimals = 4) => String(Number(v.toFixed(decimals)));

/** Decimals that serve a field: two finer than its step, 2 to 4 (metres to 0.1 mm, degrees to 0.01°). */
export function decimalsFor(step: number): number {
  const stepDecimals = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  return Math.min(4, Math.max(2, stepDecimals + 2));
}

/** The whole stored value, for the field's title (the field shows it rounded). */
export const fullNumber = (v: number, unit?: string) => `${String(v)}${unit ? ` ${unit}` : ''}`;

export function NumberField({ label, shortLabel, value, unit, scale = 1, step = 0.01, rule, onCommit }: Props) {
  const id = useId();
  const decimals = decimalsFor(step);
  const [text, setText] = useState(formatNumber(value * scale, decimals));
  const [error, setError] = useState<string | null>(null);
  // Follow outside changes (undo, another editor) in the same render, only while the field holds a
  // valid value: an invalid text stays until the user fixes it.
  const [followed, setFollowed] = useState({ value, scale, decimals });
  if (!Object.is(followed.value, value) || followed.scale !== scale || followed.decimals !== decimals) {
    setFollowed({ value, scale, decimals });
    if (!error && Number(text) !== Number(formatNumber(value * scale, decimals))) setText(formatNumber(value * scale, decimals));
  }

  const change = (next: string) => {
    setText(next);
    const checked = checkNumber(next, rule);
    if ('error' in checked) return setError(checked.error);
    setError(null);
    onCommit(checked.value / scale);
  };

  return (
    <label className={`field number-field${error ? ' invalid' : ''}`} htmlFor={id}>
      <span className="field-label">{shortLabel ?? label}</span>
      <span className="field-input">
        <input
          id={id}
          type="number"
          aria-label={shortLabel ? label : undefined}
          inputMode="decimal"
          step={step}
          value={text}
          title={error ? text : fullNumber(value * scale, unit)}
          aria-invalid={error ? true : undefined}
          aria-describedby={error ? `${id}-error` : undefined}
          onChange={(e) => change(e.target.value)}
        />
        {unit && (
          <span className="unit" aria-hidden="true">
            {unit}
          </span>
        )}
      </span>
      {error && (
        <span id={`${id}-error`} className="field-error" role="alert">
          {label}: {error}
        </span>
      )}
    </label>
  );
}

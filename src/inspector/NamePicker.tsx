// A link or joint picker filled from the loaded robot: never free text. A name the robot lacks
// (from a file, or after a robot change) stays visible and is flagged until the user picks another.
import { useId } from 'react';

type Props = { label: string; value: string; options: string[]; loading: boolean; onPick: (name: string) => void };

export function NamePicker({ label, value, options, loading, onPick }: Props) {
  const id = useId();
  const missing = !loading && !options.includes(value);
  return (
    <label className={`field name-picker${missing ? ' invalid' : ''}`} htmlFor={id}>
      <span className="field-label">{label}</span>
      <select id={id} value={value} aria-invalid={missing || undefined} onChange={(e) => onPick(e.target.value)}>
        {(missing || loading) && (
          <option value={value}>
            {value || '(none)'}
            {missing ? ' — not on this robot' : ''}
          </option>
        )}
        {options.map((name) => (
          <option key={name} value={name}>
            {name}
          </option>
        ))}
      </select>
      {missing && (
        <span className="field-error" role="alert">
          {label}: the robot has no “{value}”
        </span>
      )}
    </label>
  );
}

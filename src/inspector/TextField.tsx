// A text input that commits as the user types (merged into one undo step) and refuses blank; its
// title holds the whole text where a narrow input cuts it off.
import { useId, useState } from 'react';

type Props = { label: string; value: string; allowEmpty?: boolean; onCommit: (value: string) => void };

export function TextField({ label, value, allowEmpty = false, onCommit }: Props) {
  const id = useId();
  const [text, setText] = useState(value);
  // an outside change (undo, another editor) replaces the text, in the same render
  const [followed, setFollowed] = useState(value);
  if (followed !== value) {
    setFollowed(value);
    setText(value);
  }
  const blank = !allowEmpty && text.trim() === '';
  return (
    <label className={`field${blank ? ' invalid' : ''}`} htmlFor={id}>
      <span className="field-label">{label}</span>
      <input
        id={id}
        type="text"
        value={text}
        title={text}
        aria-invalid={blank || undefined}
        onChange={(e) => {
          setText(e.target.value);
          if (allowEmpty || e.target.value.trim() !== '') onCommit(e.target.value);
        }}
      />
      {blank && (
        <span className="field-error" role="alert">
          {label}: must not be empty
        </span>
      )}
    </label>
  );
}

// The selected state's outgoing transitions, each editable, plus "add a transition to…".
import { useState } from 'react';
import type { Program, ProgramState } from '../program/types';
import { connect } from '../store/programActions';
import { TransitionRow } from './TransitionRow';
import { useListOnReach } from './useListOnReach';

export function TransitionWidget({ state, program }: { state: ProgramState; program: Program }) {
  const outgoing = program.transitions.filter((t) => t.from === state.id);
  const targets = program.states.filter((s) => s.id !== state.id && s.kind !== 'powerOn' && !outgoing.some((t) => t.to === s.id));
  const [target, setTarget] = useState('');
  const { listed, reach } = useListOnReach();
  if (state.kind === 'powerOff') return <p className="hint">Power Off is final: no transitions leave it.</p>;
  return (
    <section className="inspector-section" aria-label={`Transitions from ${state.name}`}>
      <h3>Transitions from {state.name}</h3>
      {outgoing.length === 0 && <p className="hint">None yet. Drag from this state’s right handle to another state, or add one here.</p>}
      <ul className="transition-list">
        {outgoing.map((t) => (
          <TransitionRow key={t.id} transition={t} program={program} />
        ))}
      </ul>
      {targets.length > 0 && (
        <div className="button-row">
          <label className="field">
            <span className="field-label">New transition to</span>
            <select value={target} onChange={(e) => setTarget(e.target.value)} {...reach}>
              <option value="">Choose a state…</option>
              {(listed ? targets : []).map((s) => (
                <option key={s.id} value={s.id}>
                  {s.name}
                </option>
              ))}
            </select>
          </label>
          <button type="button" disabled={!target} onClick={() => (connect(state.id, target), setTarget(''))}>
            Add transition
          </button>
        </div>
      )}
    </section>
  );
}

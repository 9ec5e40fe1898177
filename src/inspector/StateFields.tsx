// The inspector for a state: name, kind, collapse, duplicate/delete, and its transitions.
import { KIND_LABEL } from '../program/stateEdits';
import type { Program, ProgramState } from '../program/types';
import { deleteSelection, duplicateSelection, renameStateTo, setStateCollapsed } from '../store/programActions';
import { CapturePoseFields } from './CapturePoseFields';
import { TextField } from './TextField';
import { TransitionWidget } from './TransitionWidget';

export function StateFields({ state, program }: { state: ProgramState; program: Program }) {
  return (
    <>
      <section className="inspector-section" aria-label={`State ${state.name}`}>
        <header className="inspector-title">
          <div>
            <h2 title={state.name}>{state.name}</h2>
            <p className="hint">
              {KIND_LABEL[state.kind]}
              {state.kind === 'state' ? ` · ${state.items.length} item${state.items.length === 1 ? '' : 's'}` : ''}
            </p>
          </div>
        </header>
        <TextField label="State name" value={state.name} onCommit={(name) => renameStateTo(state.id, name, `${state.id}.name`)} />
        <div className="button-row">
          {state.kind === 'state' && (
            <button type="button" onClick={() => setStateCollapsed(state.id, !state.collapsed)}>
              {state.collapsed ? 'Expand' : 'Collapse'}
            </button>
          )}
          <button type="button" onClick={duplicateSelection}>
            Duplicate
          </button>
          {state.kind !== 'powerOn' && (
            <button type="button" className="danger" onClick={deleteSelection}>
              Delete state
            </button>
          )}
        </div>
        {state.kind === 'state' && <CapturePoseFields state={state} />}
      </section>
      <TransitionWidget state={state} program={program} />
    </>
  );
}

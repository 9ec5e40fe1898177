// The right-hand panel: what is selected (state, property, group, transition) and the problems list.
import { useMemo } from 'react';
import { findItem } from '../program/itemEdits';
import { inferredWeightsIgnoringOverrides } from '../program/weights';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { GroupFields } from './GroupFields';
import { PropertyFields } from './PropertyFields';
import { StateFields } from './StateFields';
import { TransitionRow } from './TransitionRow';
import { ValidationPanel } from './ValidationPanel';

function Selected() {
  const program = useProgramStore((s) => s.program);
  const selection = useSelectionStore((s) => s.selection);
  const found = selection?.kind === 'item' ? findItem(program, selection.itemId) : undefined;
  const inferred = useMemo(() => (found ? inferredWeightsIgnoringOverrides(found.state.items) : {}), [found]);
  if (!selection) return <p className="hint inspector-empty">Select a state, a property or a transition to edit it.</p>;
  if (selection.kind === 'state') {
    const state = program.states.find((s) => s.id === selection.stateId);
    return state ? <StateFields key={state.id} state={state} program={program} /> : null;
  }
  if (selection.kind === 'transition') {
    const t = program.transitions.find((x) => x.id === selection.transitionId);
    if (!t) return null;
    return (
      <section className="inspector-section" aria-label="Transition">
        <h2>Transition</h2>
        <ul className="transition-list">
          <TransitionRow transition={t} program={program} />
        </ul>
      </section>
    );
  }
  if (!found) return null;
  return found.item.type === 'group' ? (
    <GroupFields key={found.item.id} group={found.item} />
  ) : (
    <PropertyFields key={found.item.id} property={found.item} inferred={inferred[found.item.id] ?? 0} />
  );
}

export function Inspector() {
  return (
    <aside className="inspector" aria-label="Inspector">
      <Selected />
      <ValidationPanel />
    </aside>
  );
}

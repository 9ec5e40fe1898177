// Edits one transition: target, trigger (event label or seconds), blend, delete.
import { KIND_LABEL } from '../program/stateEdits';
import type { Program, Transition, Trigger } from '../program/types';
import { deleteTransition, editTransition } from '../store/programActions';
import { useSelectionStore } from '../store/selectionStore';
import { NumberField } from '../ui/NumberField';
import { TextField } from './TextField';
import { useListOnReach } from './useListOnReach';

type Props = { transition: Transition; program: Program };

export function TransitionRow({ transition, program }: Props) {
  const apply = (patch: Parameters<typeof editTransition>[1], key?: string) => editTransition(transition.id, patch, key);
  const from = program.states.find((s) => s.id === transition.from);
  const { listed, reach } = useListOnReach();
  // the state it goes to is listed even where the editor would refuse it (back to itself, to Power On: a file can hold those), so the field shows it
  const targets = program.states.filter((s) => s.id === transition.to || (listed && s.id !== transition.from && s.kind !== 'powerOn'));
  const t = transition.trigger;
  const setType = (type: Trigger['type']) => apply({ trigger: type === 'event' ? { type, label: 'event' } : { type, seconds: 1 } });
  const selected = useSelectionStore((s) => s.selection?.kind === 'transition' && s.selection.transitionId === transition.id);
  const name = `${from?.name ?? '?'} → ${program.states.find((s) => s.id === transition.to)?.name ?? '?'}`;

  return (
    <li className={`transition-row${selected ? ' selected' : ''}`} aria-label={`Transition ${name}`}>
      <label className="field">
        <span className="field-label">Goes to</span>
        <select value={transition.to} onChange={(e) => apply({ to: e.target.value })} {...reach}>
          {targets.map((s) => (
            <option key={s.id} value={s.id}>
              {s.name}
              {s.kind !== 'state' && s.name !== KIND_LABEL[s.kind] ? ` (${KIND_LABEL[s.kind]})` : ''}
            </option>
          ))}
        </select>
      </label>
      <label className="field">
        <span className="field-label">Trigger</span>
        <select value={t.type} onChange={(e) => setType(e.target.value as Trigger['type'])}>
          <option value="timer">Timed</option>
          <option value="event">Event</option>
        </select>
      </label>
      {t.type === 'event' ? (
        <TextField label="Event label" value={t.label} onCommit={(label) => apply({ trigger: { type: 'event', label: label.trim() || label } }, 'label')} />
      ) : (
        <NumberField
          label="After"
          value={t.seconds}
          unit="s"
          step={0.1}
          rule={{ min: 0, minExclusive: true }}
          onCommit={(seconds) => apply({ trigger: { type: 'timer', seconds } }, 'seconds')}
        />
      )}
      <NumberField label="Blend" value={transition.blend} unit="s" step={0.1} rule={{ min: 0 }} onCommit={(blend) => apply({ blend }, 'blend')} />
      <button type="button" className="danger" aria-label={`Delete transition ${name}`} onClick={() => deleteTransition(transition.id)}>
        Delete
      </button>
    </li>
  );
}

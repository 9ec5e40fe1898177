// The inspector for a group: name, priority (scales its children's weights), mute.
import { updateItem } from '../program/itemEdits';
import { PRIORITIES, type GroupItem } from '../program/types';
import { PRIORITY_FACTOR } from '../program/weights';
import { deleteSelection, nudgeSelectedItem } from '../store/programActions';
import { useProgramStore } from '../store/programStore';
import { TextField } from './TextField';

const label = (p: string) => p[0].toUpperCase() + p.slice(1);

export function GroupFields({ group }: { group: GroupItem }) {
  const edit = (patch: Parameters<typeof updateItem>[2], key?: string) =>
    useProgramStore.getState().apply(updateItem(useProgramStore.getState().program, group.id, patch), key && `${group.id}.${key}`);
  return (
    <section className="inspector-section" aria-label={`Group ${group.name}`}>
      <header className="inspector-title">
        <div>
          <h2>Group</h2>
          <p className="hint">Its properties’ weights are scaled by its priority.</p>
        </div>
      </header>
      <TextField label="Group name" value={group.name} onCommit={(name) => edit({ name }, 'name')} />
      <label className="field">
        <span className="field-label">Priority</span>
        <select value={group.priority} onChange={(e) => edit({ priority: e.target.value as GroupItem['priority'] })}>
          {PRIORITIES.map((p) => (
            <option key={p} value={p}>{label(p)} (×{PRIORITY_FACTOR[p]})</option>
          ))}
        </select>
      </label>
      <label className="field checkbox-field">
        <input type="checkbox" checked={!!group.muted} onChange={(e) => edit({ muted: e.target.checked })} />
        <span>Mute the group</span>
      </label>
      <div className="button-row">
        <button type="button" onClick={() => nudgeSelectedItem(group.id, -1)}>Move up</button>
        <button type="button" onClick={() => nudgeSelectedItem(group.id, 1)}>Move down</button>
        <button type="button" className="danger" onClick={deleteSelection}>Delete group</button>
      </div>
    </section>
  );
}

// The inspector for a group: name, priority (scales its children's weights), mute.
import { PRIORITIES, type GroupItem } from '../program/types';
import { PRIORITY_FACTOR } from '../program/weights';
import { editItem } from '../store/programActions';
import { ItemOrderButtons } from './ItemOrderButtons';
import { TextField } from './TextField';

const label = (p: string) => p[0].toUpperCase() + p.slice(1);

export function GroupFields({ group }: { group: GroupItem }) {
  const edit = (patch: Parameters<typeof editItem>[1], key?: string) => editItem(group.id, patch, key);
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
            <option key={p} value={p}>
              {label(p)} (×{PRIORITY_FACTOR[p]})
            </option>
          ))}
        </select>
      </label>
      <label className="field checkbox-field">
        <input type="checkbox" checked={!!group.muted} onChange={(e) => edit({ muted: e.target.checked })} />
        <span>Mute the group</span>
      </label>
      <ItemOrderButtons itemId={group.id} what="group" />
    </section>
  );
}

// A group inside a state node: its header (name, priority) and its properties; drop blocks or
// properties on the header to add them to the group.
import { useState } from 'react';
import type { GroupItem } from '../program/types';
import { nudgeSelectedItem } from '../store/programActions';
import { useSelectionStore } from '../store/selectionStore';
import { dropTarget, writeItem } from './itemDrag';
import { ItemRow } from './ItemRow';

type Props = { group: GroupItem; stateId: string; index: number; weights: Record<string, number>; selectedItemId: string | null; withText: boolean };

export function GroupRow({ group, stateId, index, weights, selectedItemId, withText }: Props) {
  const selected = selectedItemId === group.id;
  const [overBefore, setOverBefore] = useState(false);
  const [overInto, setOverInto] = useState(false);
  return (
    <li
      className={`group-row${overBefore ? ' drop-before' : ''}${group.muted ? ' muted' : ''}`}
      {...dropTarget({ stateId, groupId: null, index }, setOverBefore)}
    >
      <button
        type="button"
        className={`group-header nodrag${selected ? ' selected' : ''}${overInto ? ' drop-into' : ''}`}
        draggable
        aria-pressed={selected}
        aria-label={`Group ${group.name}, ${group.priority} priority${group.muted ? ', muted' : ''}`}
        title={group.name}
        onDragStart={(e) => (e.stopPropagation(), writeItem(e, group.id))}
        onClick={(e) => (e.stopPropagation(), useSelectionStore.getState().select({ kind: 'item', stateId, itemId: group.id }))}
        onKeyDown={(e) => {
          if (!e.altKey || (e.key !== 'ArrowUp' && e.key !== 'ArrowDown')) return;
          e.preventDefault();
          nudgeSelectedItem(group.id, e.key === 'ArrowUp' ? -1 : 1);
        }}
        {...dropTarget({ stateId, groupId: group.id }, setOverInto)}
      >
        <span aria-hidden="true">▣</span> <span className="group-name">{group.name}</span>{' '}
        <span className={`priority priority-${group.priority}`}>{group.priority}</span>
      </button>
      <ul className="group-items">
        {group.items.length === 0 && <li className="hint drop-hint">Drop properties here</li>}
        {group.items.map((p, j) => (
          <ItemRow
            key={p.id}
            property={p}
            stateId={stateId}
            groupId={group.id}
            index={j}
            weight={weights[p.id] ?? 0}
            selected={selectedItemId === p.id}
            withText={withText}
          />
        ))}
      </ul>
    </li>
  );
}

// One property row inside a state node: category colour, name, what it acts on, its weight.
// Click selects it; Alt+↑/↓ reorders; drag moves it (drop on another row to insert before it).
import { memo, useState } from 'react';
import { BEHAVIORS, CATEGORY_STYLE } from '../program/behaviors';
import type { PropertyItem } from '../program/types';
import { formatWeight } from '../program/weights';
import { nudgeSelectedItem } from '../store/programActions';
import { useSelectionStore } from '../store/selectionStore';
import { dropTarget, writeItem } from './itemDrag';

/** `withText` false (zoomed out, or its state far from the view: rowText.ts): the row is its colour bar alone, named as before. */
type Props = { property: PropertyItem; stateId: string; groupId: string | null; index: number; weight: number; selected: boolean; withText: boolean };

function target(p: PropertyItem): string {
  const b = p.behavior as unknown as Record<string, unknown>;
  return [b.link, b.link1, b.link2, b.joint, b.joint1, b.joint2].filter((x) => typeof x === 'string').join(' ↔ ');
}

function weightText(p: { muted?: boolean; weightOverride?: number | null }, weight: number): string {
  if (p.muted) return 'muted';
  return `${p.weightOverride != null ? '✎' : 'w'} ${formatWeight(weight)}`;
}

/**
 * A row re-renders when its own props change (not for every edit of its state). Whether it is
 * selected comes from its state node: one selection subscription per state, not per row.
 */
export const ItemRow = memo(function ItemRow({ property, stateId, groupId, index, weight, selected, withText }: Props) {
  const [over, setOver] = useState(false);
  const style = CATEGORY_STYLE[BEHAVIORS[property.behavior.kind].category];
  const on = target(property);
  return (
    <li className={`item-row${over ? ' drop-before' : ''}`} {...dropTarget({ stateId, groupId, index }, setOver)}>
      <button
        type="button"
        className={`item nodrag${selected ? ' selected' : ''}${property.muted ? ' muted' : ''}`}
        style={{ ['--block-color' as string]: style.color }}
        draggable
        aria-pressed={selected}
        aria-label={`${property.name}, ${BEHAVIORS[property.behavior.kind].label}${on ? ` on ${on}` : ''}, ${weightText(property, weight)}`}
        aria-keyshortcuts="Alt+ArrowUp Alt+ArrowDown"
        title={on ? `${property.name} · ${on}` : property.name}
        onDragStart={(e) => (e.stopPropagation(), writeItem(e, property.id))}
        onClick={(e) => (e.stopPropagation(), useSelectionStore.getState().select({ kind: 'item', stateId, itemId: property.id }))}
        onKeyDown={(e) => {
          if (e.altKey && (e.key === 'ArrowUp' || e.key === 'ArrowDown')) {
            e.preventDefault();
            nudgeSelectedItem(property.id, e.key === 'ArrowUp' ? -1 : 1);
          }
        }}
      >
        {withText && (
          <>
            <span className="item-icon" aria-hidden="true">
              {style.icon}
            </span>
            <span className="item-name">
              {property.name}
              {on && <span className="item-target"> · {on}</span>}
            </span>
            <span className="item-weight" aria-hidden="true">
              {weightText(property, weight)}
            </span>
          </>
        )}
      </button>
    </li>
  );
});

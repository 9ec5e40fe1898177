// A state on the canvas: header with inline rename and collapse, then its ordered items with their
// weights. Power On has only an outgoing handle, Power Off only an incoming one.
import { Handle, Position, type NodeProps, type Node } from '@xyflow/react';
import { memo, useMemo, useState } from 'react';
import { KIND_LABEL } from '../program/stateEdits';
import type { ProgramState } from '../program/types';
import { inferWeights } from '../program/weights';
import { renameStateTo, setStateCollapsed } from '../store/programActions';
import { usePlaybackStore } from '../store/playbackStore';
import { useSelectionStore } from '../store/selectionStore';
import { GroupRow } from './GroupRow';
import { dropTarget } from './itemDrag';
import { ItemRow } from './ItemRow';
import { useRowText } from './rowText';

export type StateNodeType = Node<{ state: ProgramState }, 'brioState'>;

/**
 * Names up to this many characters fit the header of the narrowest state whatever their letters
 * (13 px semibold, ~12.5 px the widest letter): only a longer one gets the clip that ends it in an
 * ellipsis (`.state-name.long`). A clip is a paint chunk boundary of its own: one on each of 200
 * states made every repaint of the page that changes its layers ~2 ms slower.
 */
const NAME_FITS = 14;

function InlineName({ state }: { state: ProgramState }) {
  const [editing, setEditing] = useState(false);
  const [text, setText] = useState(state.name);
  const commit = () => {
    setEditing(false);
    if (text.trim() && text !== state.name) renameStateTo(state.id, text);
    else setText(state.name);
  };
  if (editing)
    return (
      <input
        className="state-name-input nodrag"
        aria-label={`Rename ${state.name}`}
        autoFocus
        value={text}
        onChange={(e) => setText(e.target.value)}
        onBlur={commit}
        onKeyDown={(e) => {
          e.stopPropagation();
          if (e.key === 'Enter') commit();
          if (e.key === 'Escape') {
            setText(state.name);
            setEditing(false);
          }
        }}
      />
    );
  return (
    <span
      className={`state-name nodrag${state.name.length > NAME_FITS ? ' long' : ''}`}
      title={state.name}
      aria-description="Double-click to rename"
      onDoubleClick={() => (setText(state.name), setEditing(true))}
    >
      {state.name}
    </span>
  );
}

/**
 * Re-renders only when its state or selection changes: an edit elsewhere in a large program (a new
 * state, an undo) gives React Flow new node objects for every state, but keeps the untouched states'
 * objects, so their nodes and rows are left alone.
 */
export const StateNode = memo(StateNodeView, (a, b) => a.data.state === b.data.state && a.selected === b.selected);

function StateNodeView({ data, selected }: NodeProps<StateNodeType>) {
  const { state } = data;
  const weights = useMemo(() => inferWeights(state.items), [state.items]);
  const [overEnd, setOverEnd] = useState(false);
  const count = state.items.length;
  const withText = useRowText(state.id);
  const active = usePlaybackStore((s) => s.activeStateId === state.id);
  const selectedItemId = useSelectionStore((s) => (s.selection?.kind === 'item' && s.selection.stateId === state.id ? s.selection.itemId : null));
  return (
    <div
      className={`state-node kind-${state.kind}${selected ? ' selected' : ''}${active ? ' active' : ''}`}
      role="group"
      aria-label={`${KIND_LABEL[state.kind]} ${state.name}`}
      aria-current={active ? 'step' : undefined}
    >
      {state.kind !== 'powerOn' && <Handle type="target" position={Position.Left} aria-label={`Into ${state.name}`} />}
      <header className="state-header">
        <span className="state-kind" aria-hidden="true">
          {state.kind === 'powerOn' ? '▶' : state.kind === 'powerOff' ? '■' : '▭'}
        </span>
        <InlineName state={state} />
        {state.kind === 'state' && (
          <button
            type="button"
            className="icon-button nodrag"
            aria-label={`${state.collapsed ? 'Expand' : 'Collapse'} ${state.name}`}
            aria-expanded={!state.collapsed}
            onClick={(e) => (e.stopPropagation(), setStateCollapsed(state.id, !state.collapsed))}
          >
            {state.collapsed ? '▸' : '▾'}
          </button>
        )}
      </header>
      {state.kind === 'state' &&
        (state.collapsed ? (
          <p className="state-summary">
            {count} item{count === 1 ? '' : 's'}
          </p>
        ) : (
          <ul className="state-items" aria-label={`Properties of ${state.name}`}>
            {state.items.map((item, i) =>
              item.type === 'property' ? (
                <ItemRow
                  key={item.id}
                  property={item}
                  stateId={state.id}
                  groupId={null}
                  index={i}
                  weight={weights[item.id] ?? 0}
                  selected={selectedItemId === item.id}
                  withText={withText}
                />
              ) : (
                <GroupRow key={item.id} group={item} stateId={state.id} index={i} weights={weights} selectedItemId={selectedItemId} withText={withText} />
              ),
            )}
            <li className={`drop-end${overEnd ? ' over' : ''}`} {...dropTarget({ stateId: state.id, groupId: null }, setOverEnd)}>
              {count === 0 ? 'Drop Behavior Properties here' : ' '}
            </li>
          </ul>
        ))}
      {state.kind !== 'powerOff' && <Handle type="source" position={Position.Right} aria-label={`Out of ${state.name}`} />}
    </div>
  );
}

// The state-machine canvas (React Flow), driven by the program store: states as nodes, transitions
// drawn by our own layer in its view (TransitionLayer). Drag between handles to connect, drop
// blocks from the picker, move states.
import {
  Background,
  Controls,
  ReactFlow,
  useReactFlow,
  useStore,
  useStoreApi,
  type Connection,
  type FitViewOptions,
  type NodeChange,
  type ReactFlowState,
} from '@xyflow/react';
import '@xyflow/react/dist/style.css';
import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { transitionLabel } from '../program/layout';
import { KIND_LABEL } from '../program/stateEdits';
import type { ProgramState, Transition } from '../program/types';
import { connect, moveStatesTo } from '../store/programActions';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore, type Selection } from '../store/selectionStore';
import { useUiStore } from '../store/uiStore';
import { hasBlock, readBlock } from './blockDrag';
import { ArrangeButton } from './ArrangeButton';
import { addBehaviorStateInView, addStateInView, registerCanvasView, viewRect, warmUpAdd } from './canvasView';
import { edgeLanes } from './edgeRoute';
import { dropAt } from './itemDrag';
import { OverviewMap } from './OverviewMap';
import { showTextFor, statesInReach } from './rowText';
import { stableItem, type ItemMemo } from './stableItem';
import { StateNode, type StateNodeType } from './StateNode';
import { TransitionLayer } from './TransitionLayer';

const nodeTypes = { brioState: StateNode };
/** Fitting never zooms past 100 % (node text at its own size) and keeps clear of the zoom bar at the bottom. */
const FIT: FitViewOptions = { padding: { top: '16px', left: '16px', right: '16px', bottom: '52px' }, maxZoom: 1 };
const nodeMemo: ItemMemo<ProgramState, StateNodeType> = new WeakMap();
/**
 * Each state's measured size, given to its next node object so React Flow never hides the node to
 * re-measure it. Not React state: a measurement alone re-renders nothing (React Flow has it already).
 */
const measuredSizes = new Map<string, { width: number; height: number }>();

// React Flow hands its click handlers to every node wrapper as props: a new function on each
// render of the canvas re-rendered all of them (200 in a 200-state program) on every edit. These
// never change.
const select = (s: Selection) => useSelectionStore.getState().select(s);
const onNodeClick = (_: unknown, node: StateNodeType) => select({ kind: 'state', stateId: node.id });
const onPaneClick = () => select(null);
const onConnect = (c: Connection) => void (c.source && c.target && connect(c.source, c.target));
/**
 * Below this zoom a row's 12 px text is under 5 px, not legible: the rows show as their colour bars
 * (rowText.ts; `.far-out` in editor.css for the groups' and transitions' labels), which spares the
 * browser thousands of text runs on every repaint.
 */
export const LEGIBLE_ZOOM = 0.4;

let lastEndpointNames: Record<string, string> = {};

/**
 * The names of the states the transitions join, by id: the object of the last call while those
 * names are the same, so that an edit that renames none of them (adding a state, editing one's
 * properties) leaves the 200 edges of a large program unvisited.
 */
function endpointNamesOf(transitions: Transition[], states: ProgramState[]): Record<string, string> {
  const byId = new Map(states.map((s) => [s.id, s.name]));
  const names: Record<string, string> = {};
  for (const t of transitions) for (const id of [t.from, t.to]) names[id] = byId.get(id) ?? id;
  const [keys, last] = [Object.keys(names), lastEndpointNames];
  if (keys.length === Object.keys(last).length && keys.every((k) => last[k] === names[k])) return last;
  return (lastEndpointNames = names);
}

export function StateCanvas() {
  const program = useProgramStore((s) => s.program);
  // what the nodes and edges show of the selection (selecting another state leaves the edges alone)
  const selectedStateId = useSelectionStore((s) => (s.selection?.kind === 'transition' ? null : (s.selection?.stateId ?? null)));
  const selectedTransitionId = useSelectionStore((s) => (s.selection?.kind === 'transition' ? s.selection.transitionId : null));
  const [dragging, setDragging] = useState<Record<string, { x: number; y: number }>>({});
  const flow = useReactFlow();
  const loads = useProgramStore((s) => s.loads);
  const farOut = useStore((s) => s.transform[2] < LEGIBLE_ZOOM);
  const store = useStoreApi();
  useEffect(() => {
    // the states whose rows carry their text follow the view (rowText.ts)
    const follow = (s: ReactFlowState) => showTextFor(statesInReach(s, LEGIBLE_ZOOM));
    follow(store.getState());
    return store.subscribe(follow);
  }, [store]);
  useEffect(() => {
    // a newly opened program: fit it once React Flow has measured the new nodes, then warm up the add
    const t = setTimeout(() => void flow.fitView(FIT), 60);
    const idle = setTimeout(() => (typeof requestIdleCallback === 'function' ? requestIdleCallback(warmUpAdd, { timeout: 2000 }) : warmUpAdd()), 1000); // Safari has no idle callback
    return () => (clearTimeout(t), clearTimeout(idle));
  }, [loads, flow]);
  useEffect(
    () =>
      registerCanvasView({
        visible: () => viewRect(store.getState()),
        sizes: () => measuredSizes,
        center: (r, slide) => void flow.setCenter(r.x + r.width / 2, r.y + r.height / 2, { zoom: flow.getZoom(), duration: slide ? 200 : 0 }),
        fit: () => void flow.fitView({ ...FIT, duration: 200 }),
      }),
    [flow, store],
  );

  // an unchanged state or transition keeps its object (stableItem), so React Flow re-renders only what an edit touched
  const nodes: StateNodeType[] = useMemo(
    () =>
      program.states.map((state) => {
        const selected = selectedStateId === state.id;
        const position = dragging[state.id] ?? state.position;
        return stableItem(nodeMemo, state, [position, selected], () => ({
          id: state.id,
          type: 'brioState' as const,
          position,
          data: { state },
          // the focusable wrapper around StateNode (Tab reaches it); Enter / F2 handled by onCanvasKey
          ariaLabel: `${state.name} (${KIND_LABEL[state.kind]}): Enter selects, F2 renames`,
          measured: measuredSizes.get(state.id),
          selected,
        }));
      }),
    [program.states, dragging, selectedStateId],
  );
  const names = useMemo(() => endpointNamesOf(program.transitions, program.states), [program.transitions, program.states]);
  const lanes = useMemo(() => edgeLanes(program.transitions, transitionLabel), [program.transitions]);

  // the drag positions as of the last render, for a drag's end (onNodesChange keeps one identity:
  // React Flow puts it in its store, and a new one each render notified every node)
  const lastDragging = useRef(dragging);
  useEffect(() => void (lastDragging.current = dragging), [dragging]);
  const onNodesChange = useCallback((changes: NodeChange<StateNodeType>[]) => {
    for (const c of changes) if (c.type === 'dimensions' && c.dimensions) measuredSizes.set(c.id, c.dimensions);
    for (const c of changes) {
      if (c.type !== 'position' || !c.position) continue;
      if (c.dragging) setDragging((d) => ({ ...d, [c.id]: c.position! }));
    }
    const ended = changes.filter((c): c is Extract<NodeChange<StateNodeType>, { type: 'position' }> => c.type === 'position' && c.dragging === false);
    if (ended.length > 0) {
      const positions: Record<string, { x: number; y: number }> = {};
      for (const c of ended) {
        const pos = c.position ?? lastDragging.current[c.id];
        if (pos) positions[c.id] = pos;
      }
      moveStatesTo(positions);
      setDragging({});
    }
  }, []);

  const onDrop = (e: React.DragEvent) => {
    // on a state (its header or border, outside its item list): into that state, at the end
    const onState = (e.target as HTMLElement).closest<HTMLElement>('.react-flow__node')?.dataset.id;
    if (onState && dropAt(e, { stateId: onState, groupId: null })) return void e.preventDefault();
    const block = readBlock(e);
    if (!block) return;
    e.preventDefault();
    const position = flow.screenToFlowPosition({ x: e.clientX, y: e.clientY });
    // the new state is centred on the drop point, or moved to the nearest spot free of other states
    if (block.type === 'behavior') addBehaviorStateInView(block.kind, position);
    else if (block.structure === 'group') useUiStore.getState().notify('Drop a group into a state.', 'error');
    else addStateInView(block.structure, position);
  };

  /** A focused state (React Flow's node wrapper): Enter selects it, F2 starts the inline rename. */
  const onCanvasKey = (e: React.KeyboardEvent) => {
    const node = e.target as HTMLElement;
    if (!node.classList?.contains('react-flow__node') || !node.dataset.id) return;
    if (e.key === 'Enter') select({ kind: 'state', stateId: node.dataset.id });
    else if (e.key === 'F2') node.querySelector('.state-name')?.dispatchEvent(new MouseEvent('dblclick', { bubbles: true }));
    else return;
    e.preventDefault();
  };

  return (
    <div
      className={`state-canvas${farOut ? ' far-out' : ''}`}
      role="region"
      aria-label="State machine"
      onKeyDown={onCanvasKey}
      onDragOver={(e) => hasBlock(e) && (e.preventDefault(), (e.dataTransfer.dropEffect = 'copy'))}
      onDrop={onDrop}
    >
      <ReactFlow<StateNodeType>
        nodes={nodes}
        nodeTypes={nodeTypes}
        onNodesChange={onNodesChange}
        onConnect={onConnect}
        onNodeClick={onNodeClick}
        onPaneClick={onPaneClick}
        deleteKeyCode={null}
        zoomOnDoubleClick={false}
        autoPanOnNodeFocus={false}
        fitView
        fitViewOptions={FIT}
        minZoom={0.2}
        proOptions={{ hideAttribution: true }}
        colorMode="dark"
      >
        <TransitionLayer transitions={program.transitions} lanes={lanes} names={names} selectedId={selectedTransitionId} />
        <Background gap={24} />
        <OverviewMap />
        <Controls aria-label="Zoom and fit controls" orientation="horizontal" fitViewOptions={FIT}>
          <ArrangeButton />
        </Controls>
      </ReactFlow>
    </div>
  );
}

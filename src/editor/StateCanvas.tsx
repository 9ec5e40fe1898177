// The state-machine canvas: Power On → Reach → Power Off for the foundation slice.
import { Background, Controls, MiniMap, ReactFlow, type Edge, type Node } from '@xyflow/react';
import '@xyflow/react/dist/style.css';

const nodes: Node[] = [
  { id: 'power-on', type: 'input', position: { x: 0, y: 80 }, data: { label: 'Power On' }, className: 'node-power-on' },
  { id: 'reach', position: { x: 220, y: 80 }, data: { label: 'Reach' }, className: 'node-state' },
  { id: 'power-off', type: 'output', position: { x: 440, y: 80 }, data: { label: 'Power Off' }, className: 'node-power-off' },
];
const edges: Edge[] = [
  { id: 'on-reach', source: 'power-on', target: 'reach', animated: true },
  { id: 'reach-off', source: 'reach', target: 'power-off', label: 'event: stop' },
];

export function StateCanvas() {
  return (
    <div className="state-canvas" role="region" aria-label="State machine">
      <ReactFlow defaultNodes={nodes} defaultEdges={edges} fitView proOptions={{ hideAttribution: true }} colorMode="dark">
        <Background />
        <MiniMap pannable zoomable ariaLabel="State machine minimap" />
        <Controls />
      </ReactFlow>
    </div>
  );
}

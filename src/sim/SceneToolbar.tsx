// Over the simulator: the proximity-lines toggle (the collision view toggle is the robot
// overlay's), adding environment objects, and the gizmo mode and delete for the selected object.
import { BEHAVIORS } from '../program/behaviors';
import { findItem } from '../program/itemEdits';
import { useProgramStore } from '../store/programStore';
import { useSelectionStore } from '../store/selectionStore';
import { ENVIRONMENT_KINDS, type EnvironmentKind } from '../program/environmentEdits';
import { addObstacle, removeObstacle } from '../store/programActions';
import { useSceneStore, type GizmoMode } from './sceneStore';
import '../playback/ui/playback.css';
import './scene.css';

const MODES: [GizmoMode, string][] = [
  ['translate', 'Move'],
  ['rotate', 'Rotate'],
  ['scale', 'Resize'],
];

export function SceneToolbar() {
  const { showProximity, setShowProximity, selectedShape, selectShape, gizmoMode, setGizmoMode } = useSceneStore();
  // The gizmo modes matter for an environment object and an ellipse goal (a bounding region) only.
  const selection = useSelectionStore((s) => s.selection);
  const program = useProgramStore((s) => s.program);
  const found = selection?.kind === 'item' ? findItem(program, selection.itemId) : undefined;
  const boundingSelected = found?.item.type === 'property' && BEHAVIORS[found.item.behavior.kind].goal?.gizmo === 'ellipse';
  const add = (kind: EnvironmentKind) => {
    const name = addObstacle(kind);
    if (name) selectShape(name);
  };
  const remove = () => {
    if (!selectedShape) return;
    if (removeObstacle(selectedShape)) selectShape(null);
  };
  return (
    <div className="scene-toolbar" role="toolbar" aria-label="Scene">
      <div className="row">
        <label title="Lines between the closest points of near collision bodies (red: touching, amber: close)">
          <input type="checkbox" checked={showProximity} onChange={(e) => setShowProximity(e.target.checked)} /> Proximity lines
        </label>
        <select aria-label="Add object" value="" onChange={(e) => e.target.value && add(e.target.value as EnvironmentKind)}>
          <option value="">+ Add object…</option>
          {ENVIRONMENT_KINDS.map((k) => (
            <option key={k} value={k}>
              {k}
            </option>
          ))}
        </select>
      </div>
      {(selectedShape || boundingSelected) && (
        <div className="row">
          <span role="radiogroup" aria-label="Gizmo mode" className="modes" title="What the gizmo of an object or a bounding region does">
            {MODES.map(([mode, label]) => (
              <button key={mode} type="button" role="radio" aria-checked={gizmoMode === mode} onClick={() => setGizmoMode(mode)}>
                {label}
              </button>
            ))}
          </span>
          {selectedShape && (
            <>
              <span className="selected-shape" data-testid="selected-shape">
                {selectedShape}
              </span>
              <button type="button" onClick={remove} aria-label={`Delete ${selectedShape}`}>
                Delete
              </button>
              <button type="button" onClick={() => selectShape(null)} aria-label="Deselect object">
                ✕
              </button>
            </>
          )}
        </div>
      )}
    </div>
  );
}

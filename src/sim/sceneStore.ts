// What the simulator shows and which scene object is being edited (view state, not the program).
import { create } from 'zustand';

export type GizmoMode = 'translate' | 'rotate' | 'scale';

type SceneStore = {
  showProximity: boolean;
  /** The environment object whose gizmo is shown (by shape name). */
  selectedShape: string | null;
  gizmoMode: GizmoMode;
  setShowProximity: (show: boolean) => void;
  selectShape: (name: string | null) => void;
  setGizmoMode: (mode: GizmoMode) => void;
};

export const useSceneStore = create<SceneStore>()((set) => ({
  showProximity: false,
  selectedShape: null,
  gizmoMode: 'translate',
  setShowProximity: (showProximity) => set({ showProximity }),
  selectShape: (selectedShape) => set({ selectedShape }),
  setGizmoMode: (gizmoMode) => set({ gizmoMode }),
}));

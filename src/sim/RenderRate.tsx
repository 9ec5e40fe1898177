// Counts the frames the simulator draws, for the status bar's "drawn fps" (the worker's solved
// frames are counted apart: the two differ when the page or the GPU is busy).
import { useFrame } from '@react-three/fiber';
import { recordRender } from '../store/liveStore';

export function RenderRate() {
  useFrame(() => recordRender(performance.now()));
  return null;
}

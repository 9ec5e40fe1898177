import type { Transform } from '../solver/types';
import { liveStore } from '../store/liveStore';

/** The solved world transform of a link in the last frame, if any. */
export function linkWorld(link: string): Transform | null {
  return liveStore.getState().lastState?.frames.find((f) => f.link === link)?.world ?? null;
}

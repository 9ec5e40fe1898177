// What the studio shows of the robot link: React state (status, armed, the last message, settings)
// and a vanilla store for the robot's fast joint feedback (read in useFrame and by the joint plot).
import { create } from 'zustand';
import { createStore } from 'zustand/vanilla';
import { FrameHistory } from '../store/frameHistory';
import { HISTORY_SECONDS } from '../store/liveStore';
import { DEFAULT_LINK_SETTINGS, loadLinkSettings, type LinkSettings } from './linkSettings';
import type { LinkStatus } from './types';

export type LinkUiState = {
  settings: LinkSettings;
  status: LinkStatus;
  armed: boolean;
  /** Why publishing stopped or arming was refused, or what was ignored (null when all is well). */
  message: string | null;
  /** Joint names in the robot's last joint state. */
  robotJoints: string[] | null;
  /** Commands sent in the last second (sampled a few times a second). */
  publishedPerSecond: number;
  /** The last event the robot sent and the playback time it arrived at (null when not playing). */
  lastEvent: { label: string; playbackTime: number | null } | null;
};

export const useLinkStore = create<LinkUiState>()(() => ({
  settings: typeof localStorage === 'undefined' ? DEFAULT_LINK_SETTINGS : loadLinkSettings(localStorage),
  status: { phase: 'idle' },
  armed: false,
  message: null,
  robotJoints: null,
  publishedPerSecond: 0,
  lastEvent: null,
}));

export type FeedbackState = {
  /** Increments on every joint state from the robot. */
  frame: number;
  /** The robot's joints, by name. */
  positions: Map<string, number>;
  /** The robot's values of the program's joints (liveStore.jointNames order), over the same time axis as liveStore.joints. */
  history: FrameHistory;
};

export const feedbackStore = createStore<FeedbackState>(() => ({ frame: 0, positions: new Map(), history: new FrameHistory(60 * HISTORY_SECONDS) }));

export function clearFeedback() {
  feedbackStore.getState().history.clear(0);
  feedbackStore.setState({ frame: 0, positions: new Map() });
}

// The studio's robot link: one Foxglove link and its commander, started on first use. Every solved
// frame goes to the commander (which publishes only when armed); the robot's joint states feed the
// ghost and the joint plot; a robot event whose text is one of the program's event labels fires
// it in playback (the buttons' rule: first to fire wins), logged as from the robot.
import { liveStore, onLoopFrame } from '../store/liveStore';
import { selectIsRunning, usePlaybackStore } from '../store/playbackStore';
import { useProgramStore } from '../store/programStore';
import { LinkCommander } from './commander';
import { FoxgloveLink } from './foxgloveLink';
import { saveLinkSettings, type LinkSettings } from './linkSettings';
import { clearFeedback, feedbackStore, useLinkStore } from './linkStore';
import type { JointSample, LinkSocket } from './types';

type Controller = { link: FoxgloveLink; commander: LinkCommander };
let controller: Controller | null = null;

const browserSocket = (url: string, protocols: string[]) => new WebSocket(url, protocols) as LinkSocket;

function syncCommander(commander: LinkCommander) {
  useLinkStore.setState({ armed: commander.armed, message: commander.message, robotJoints: commander.robotJoints });
}

function recordFeedback(sample: JointSample) {
  const positions = new Map(sample.names.map((n, i) => [n, sample.positions[i]]));
  const live = liveStore.getState();
  const fb = feedbackStore.getState();
  const t = live.joints.latestTime();
  // One sample per solved frame, on the joint plot's time axis; joints the robot lacks are NaN (not drawn).
  if (live.joints.size && (fb.history.size === 0 || t > fb.history.latestTime()))
    fb.history.push(
      t,
      live.jointNames.map((n) => positions.get(n) ?? NaN),
    );
  feedbackStore.setState({ frame: fb.frame + 1, positions });
}

function fireRobotEvent(label: string) {
  useLinkStore.setState({ lastEvent: { label, playbackTime: liveStore.getState().playbackTime } });
  const playback = usePlaybackStore.getState();
  const labels = new Set(useProgramStore.getState().program.transitions.flatMap((t) => (t.trigger.type === 'event' ? [t.trigger.label] : [])));
  if (!labels.has(label)) return useLinkStore.setState({ message: `the robot sent "${label.slice(0, 60)}", which is no event of this program: ignored` });
  if (!selectIsRunning(playback)) return useLinkStore.setState({ message: `the robot sent "${label}" while nothing was playing: ignored` });
  playback.send({ type: 'fire', label, source: 'robot' });
}

function start(): Controller {
  if (controller) return controller;
  const link = new FoxgloveLink(browserSocket);
  const commander = new LinkCommander(link, { rateHz: useLinkStore.getState().settings.rateHz });
  link.onStatus((status) => {
    // The commander heard this status first (its listener came first) and forgot a lost robot's joints.
    useLinkStore.setState({ status, robotJoints: commander.robotJoints });
    if (status.phase !== 'connected') clearFeedback();
  });
  commander.onChange(() => syncCommander(commander));
  link.onJoints(recordFeedback);
  link.onEvent(fireRobotEvent);
  onLoopFrame((frame) =>
    commander.frame({
      jointNames: liveStore.getState().jointNames,
      positions: frame.state.jointValues,
      solverTime: frame.solverTime,
      mode: frame.status.mode,
      speed: frame.status.speed,
      overrun: frame.overrun,
    }),
  );
  setInterval(() => {
    const rate = commander.publishedPerSecond();
    if (rate !== useLinkStore.getState().publishedPerSecond) useLinkStore.setState({ publishedPerSecond: rate });
  }, 250);
  controller = { link, commander };
  return controller;
}

export function updateLinkSettings(patch: Partial<LinkSettings>, storage: Storage = localStorage) {
  const settings = { ...useLinkStore.getState().settings, ...patch };
  useLinkStore.setState({ settings });
  saveLinkSettings(storage, settings);
  if (controller) controller.commander.rateHz = settings.rateHz;
}

export function connectLink() {
  const { settings } = useLinkStore.getState();
  start().link.connect(settings.url, settings.topics);
}

export function disconnectLink() {
  controller?.commander.halt('disconnected: stopped publishing');
  controller?.link.disconnect();
}

/** Arms the link for the program's joints at the current speed (or says why not, in the store). */
export function armLink() {
  const { commander } = start();
  commander.arm(liveStore.getState().jointNames, usePlaybackStore.getState().speed);
}

/** The always-visible Stop: publishing stops at once and the panel says so. */
export function stopLink() {
  controller?.commander.halt('stopped by the designer: nothing is published until you arm again');
}

declare global {
  interface Window {
    /** For end-to-end tests: the robot link's stores. */
    __brioLink?: { ui: typeof useLinkStore; feedback: typeof feedbackStore };
  }
}
if (typeof window !== 'undefined') window.__brioLink = { ui: useLinkStore, feedback: feedbackStore };

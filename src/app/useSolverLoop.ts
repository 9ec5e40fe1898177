// The bridge runtime ⇄ solver ⇄ stores: loads the program's robot, sends the compiled program to
// the worker's playback session after every edit, previews the selected state, passes playback
// commands, and feeds the worker's fixed-rate frames to liveStore (fast) and playbackStore (changes).
import { useEffect } from 'react';
import { compileForRobot } from '../playback/compileForRobot';
import { recordRunFrame, recordRunLog, type RecordingContext } from '../store/runRecording';
import type { CompiledProgram, Program } from '../program/types';
import { useObstacleCheck } from './useObstacleCheck';
import { useRobotLoader } from './useRobotLoader';
import { SolverClient } from '../worker/SolverClient';
import { isWorkerLoss, SolverRequestError, type SolverErrorData } from '../worker/protocol';
import { liveStore, recordLoopFrame, showRobotJoints } from '../store/liveStore';
import { selectHasRun, usePlaybackStore, type PlaybackController } from '../store/playbackStore';
import { useProgramStore } from '../store/programStore';
import { useRobotStore, type RobotStoreState } from '../store/robotStore';
import { selectSelectedStateId, useSelectionStore } from '../store/selectionStore';
import { useSceneStore } from '../sim/sceneStore';

const message = (e: unknown) => (e instanceof Error ? e.message : String(e));
/** The worker died under a request (a crash, a trapped wasm instance): `lost` answers it, not the request's own handler. */
const workerLost = (e: unknown) => e instanceof SolverRequestError && isWorkerLoss(e.kind);
/** A worker lost this soon after the one before is not restarted at once (a program that crashes it would crash every new one): Play restarts it. */
const RESTART_PAUSE_MS = 10_000;
const sameNames = (a: readonly string[], b: readonly string[]) => a.length === b.length && a.every((n, i) => n === b[i]);

/** Whether the loaded robot is the one the program names (a preset by id; an embedded URDF as loaded). */
function robotMatches(program: Program, robot: RobotStoreState): boolean {
  if (!robot.urdf || !robot.info) return false;
  return 'preset' in program.robot ? robot.presetId === program.robot.preset : robot.presetId === '';
}

/** One worker's solve loop for as long as the studio is open: what it runs, what liveStore shows. */
class SolverLoop {
  private readonly client = new SolverClient();
  private readonly playback = usePlaybackStore.getState();
  private recording: RecordingContext | null = null;
  private loadedProgram: Program | null = null;
  private loadedUrdf: string | null = null;
  // The robot liveStore shows, and the robot of the program the worker runs: after a robot change
  // whose program fails to load, the worker still solves the old one; its frames are not shown.
  private shownUrdf: string | null = null;
  private runningUrdf: string | null = null;
  private alive = true;

  constructor() {
    this.client.onWorkerError = (e) => this.lost(e);
    this.client.onLoopError = (e) => this.playback.setProblem({ kind: 'stopped', message: `the solver stopped: ${e.message}` });
    this.client.onFrame = this.showFrame;
    this.playback.setController(this.control);
  }

  private showFrame: SolverClient['onFrame'] = (frame) => {
    if (!this.alive || this.runningUrdf !== this.shownUrdf) return;
    recordLoopFrame(frame, performance.now());
    this.playback.applyStatus(frame.status);
    if (this.recording) recordRunFrame(frame, this.recording);
  };

  private lastLoss = -Infinity;

  /**
   * The worker died: the run it played is over, which the page shows at once; the program goes into
   * a new worker (the client starts one with the next request), and a load that works clears the error.
   */
  private lost(e: SolverErrorData) {
    useRobotStore.getState().setError(e);
    const now = performance.now();
    const restart = now - this.lastLoss >= RESTART_PAUSE_MS;
    this.lastLoss = now;
    const running = selectHasRun(usePlaybackStore.getState());
    this.playback.lose(`${running ? 'the run ended: ' : ''}${e.message}; ${restart ? 'a new solver took over' : 'Play starts a new solver'}`);
    if (!restart) return;
    this.loadedProgram = null;
    this.requestLoad();
  }

  private control: PlaybackController = (command) => {
    this.client.control(command).then(
      ({ status, fired }) => {
        this.playback.applyStatus(status);
        if (this.recording) recordRunLog(status.log, this.recording);
        if (fired && !fired.ok) this.playback.setProblem({ kind: 'command', message: fired.message });
      },
      (e) => workerLost(e) || this.playback.setProblem({ kind: 'command', message: message(e) }),
    );
  };

  /** Previews the selected state (none if the running program does not have it). */
  preview() {
    const stateId = selectSelectedStateId(useSelectionStore.getState());
    const states = this.loadedProgram?.states ?? [];
    this.client.control({ type: 'preview', stateId: states.some((s) => s.id === stateId) ? stateId : null }).catch(() => {});
  }

  private loadQueued = false;

  /**
   * `load` after the current task (an edit's click, a step of a drag): the page paints the edit
   * before the program is compiled and sent (a few ms for 2 000 properties), and a burst of edits is
   * sent once. The session previews the selected state again when the new program is in.
   */
  requestLoad() {
    if (this.loadQueued) return;
    this.loadQueued = true;
    setTimeout(() => {
      this.loadQueued = false;
      if (this.alive) this.load();
    }, 0);
  }

  /** Sends the program to the worker when it or the robot changed, once the robot is the program's. */
  load() {
    const program = useProgramStore.getState().program;
    const robot = useRobotStore.getState();
    if (!robotMatches(program, robot)) return this.holdWithoutRobot(robot);
    if (program === this.loadedProgram && robot.urdf === this.loadedUrdf) return;
    const urdf = robot.urdf!;
    if (urdf !== this.shownUrdf) {
      this.shownUrdf = urdf;
      showRobotJoints(robot.info!.jointNames);
    }
    let compiled: CompiledProgram;
    try {
      compiled = compileForRobot(program, { urdf, linkShapes: robot.linkShapes });
    } catch (e) {
      this.playback.setProblem({ kind: 'unplayable', message: `the program cannot be played: ${message(e)}` });
      return;
    }
    const first = this.loadedUrdf !== urdf;
    this.loadedProgram = program;
    this.loadedUrdf = urdf;
    this.client.loadProgram(urdf, compiled).then(
      (loaded) => {
        if (!loaded || !this.alive || this.loadedProgram !== program) return; // unloaded or superseded meanwhile
        this.runningUrdf = urdf;
        this.recording = { programName: program.name, robotName: robot.name, jointNames: loaded.robot.jointNames, program: compiled };
        // the same names after an edit keep their array: the 3D view redraws when the joints it shows change
        const shown = liveStore.getState().jointNames;
        if (!sameNames(shown, loaded.robot.jointNames)) liveStore.setState({ jointNames: loaded.robot.jointNames });
        this.playback.applyStatus(loaded.status);
        this.playback.clearProblem('refused');
        const error = useRobotStore.getState().error;
        if (error && isWorkerLoss(error.kind)) useRobotStore.getState().setError(null); // a new worker runs it
        if (first || loaded.status.mode === 'preview') this.preview();
      },
      (e) => this.alive && !workerLost(e) && this.playback.refuse(`the solver refused the program: ${message(e)}`),
    );
  }

  /**
   * The program names a robot that failed to load (the one before stays shown): the worker drops the
   * program it plays, which is not this one, so Play cannot run it; choosing a robot loads this one.
   */
  private holdWithoutRobot(robot: RobotStoreState) {
    if (robot.loading || !robot.error || isWorkerLoss(robot.error.kind) || usePlaybackStore.getState().mode === 'refused') return;
    this.loadedProgram = null;
    // once the worker has it: the frames it sent before come first, and they say it was running
    this.client.unloadProgram().then(
      () => this.alive && this.loadedProgram === null && this.playback.refuse(null),
      () => {},
    );
  }

  /** Proximity pairs in the frames only while the scene shows them (the queries cost solve time). */
  showProximity() {
    this.client.setProximity(useSceneStore.getState().showProximity).catch(() => {});
  }

  dispose() {
    this.alive = false;
    this.playback.setController(null);
    this.client.dispose();
  }
}

export function useSolverLoop() {
  useRobotLoader();
  useObstacleCheck();

  useEffect(() => {
    const loop = new SolverLoop();
    loop.showProximity();
    loop.load();
    const unsubscribe = [
      useProgramStore.subscribe((s, prev) => s.program !== prev.program && loop.requestLoad()),
      useRobotStore.subscribe(
        (s, prev) => (s.urdf !== prev.urdf || s.linkShapes !== prev.linkShapes || s.info !== prev.info || s.error !== prev.error) && loop.requestLoad(),
      ),
      useSelectionStore.subscribe((s, prev) => selectSelectedStateId(s) !== selectSelectedStateId(prev) && loop.preview()),
      useSceneStore.subscribe((s, prev) => s.showProximity !== prev.showProximity && loop.showProximity()),
    ];
    return () => {
      unsubscribe.forEach((u) => u());
      loop.dispose();
    };
  }, []);
}

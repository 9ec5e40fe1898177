// The bridge runtime ⇄ solver ⇄ stores: loads the program's robot, sends the compiled program to
// the worker's playback session after every edit, previews the selected state, passes playback
// commands, and feeds the worker's fixed-rate frames to liveStore (fast) and playbackStore (changes).
import { useEffect } from 'react';
import { compileForRobot } from '../playback/compileForRobot';
import { recordRunFrame, recordRunLog, type RecordingContext } from '../store/runRecording';
import type { Program } from '../program/types';
import { useObstacleCheck } from './useObstacleCheck';
import { useRobotLoader } from './useRobotLoader';
import { SolverClient } from '../worker/SolverClient';
import { liveStore, recordLoopFrame, showRobotJoints } from '../store/liveStore';
import { usePlaybackStore } from '../store/playbackStore';
import { useProgramStore } from '../store/programStore';
import { useRobotStore, type RobotStoreState } from '../store/robotStore';
import { selectSelectedStateId, useSelectionStore } from '../store/selectionStore';
import { useSceneStore } from '../sim/sceneStore';

const message = (e: unknown) => (e instanceof Error ? e.message : String(e));

/** Whether the loaded robot is the one the program names (a preset by id; an embedded URDF as loaded). */
function robotMatches(program: Program, robot: RobotStoreState): boolean {
  if (!robot.urdf || !robot.info) return false;
  return 'preset' in program.robot ? robot.presetId === program.robot.preset : robot.presetId === '';
}

export function useSolverLoop() {
  useRobotLoader();
  useObstacleCheck();

  useEffect(() => {
    const client = new SolverClient();
    const playback = usePlaybackStore.getState();
    let recording: RecordingContext | null = null;
    let loadedProgram: Program | null = null;
    let loadedUrdf: string | null = null;
    // The robot liveStore shows, and the robot of the program the worker runs: after a robot change
    // whose program fails to load, the worker still solves the old one; its frames are not shown.
    let shownUrdf: string | null = null;
    let runningUrdf: string | null = null;
    let alive = true;

    client.onWorkerError = (e) => useRobotStore.getState().setError(e);
    client.onLoopError = (e) => playback.setProblem(`the solver stopped: ${e.message}`);
    client.onFrame = (frame) => {
      if (!alive || runningUrdf !== shownUrdf) return;
      recordLoopFrame(frame, performance.now());
      playback.applyStatus(frame.status);
      if (recording) playback.setRecordedFrames(recordRunFrame(frame, recording));
    };

    const preview = () => {
      const stateId = selectSelectedStateId(useSelectionStore.getState());
      const states = loadedProgram?.states ?? [];
      client.control({ type: 'preview', stateId: states.some((s) => s.id === stateId) ? stateId : null }).catch(() => {});
    };

    const load = () => {
      const program = useProgramStore.getState().program;
      const robot = useRobotStore.getState();
      if (!robotMatches(program, robot) || (program === loadedProgram && robot.urdf === loadedUrdf)) return;
      if (robot.urdf !== shownUrdf) {
        shownUrdf = robot.urdf;
        showRobotJoints(robot.info!.jointNames);
      }
      let compiled;
      try {
        compiled = compileForRobot(program, { urdf: robot.urdf!, linkShapes: robot.linkShapes });
      } catch (e) {
        playback.setProblem(`the program cannot be played: ${message(e)}`);
        return;
      }
      const first = loadedUrdf !== robot.urdf;
      loadedProgram = program;
      loadedUrdf = robot.urdf;
      const urdf = robot.urdf;
      client.loadProgram(urdf!, compiled).then(
        (loaded) => {
          if (!loaded || !alive) return;
          runningUrdf = urdf;
          recording = { programName: program.name, robotName: robot.name, jointNames: loaded.robot.jointNames, program: compiled };
          liveStore.setState({ jointNames: loaded.robot.jointNames });
          playback.applyStatus(loaded.status);
          if (usePlaybackStore.getState().problem?.startsWith('the solver refused')) playback.setProblem(null);
          if (first || loaded.status.mode === 'preview') preview();
        },
        (e) => alive && playback.setProblem(`the solver refused the program: ${message(e)}`),
      );
    };

    playback.setController((command) => {
      client.control(command).then(
        ({ status, fired }) => {
          playback.applyStatus(status);
          if (recording) recordRunLog(status.log, recording);
          if (fired && !fired.ok) playback.setProblem(fired.message);
        },
        (e) => playback.setProblem(message(e)),
      );
    });

    const proximity = () => void client.setProximity(useSceneStore.getState().showProximity).catch(() => {});
    proximity();
    load();
    const unsubProgram = useProgramStore.subscribe((s, prev) => s.program !== prev.program && load());
    const unsubRobot = useRobotStore.subscribe((s, prev) => (s.urdf !== prev.urdf || s.linkShapes !== prev.linkShapes || s.info !== prev.info) && load());
    const unsubScene = useSceneStore.subscribe((s, prev) => s.showProximity !== prev.showProximity && proximity());
    const unsubSelection = useSelectionStore.subscribe((s, prev) => selectSelectedStateId(s) !== selectSelectedStateId(prev) && preview());

    return () => {
      alive = false;
      unsubProgram();
      unsubRobot();
      unsubSelection();
      unsubScene();
      playback.setController(null);
      client.dispose();
    };
  }, []);
}

// Set-up step for the robot-link tests: a Python venv `.venv-robot/` (git-ignored) with the pinned
// Foxglove SDK, whose own WebSocket server the stand-in robot (scripts/robot/stand_in_robot.py) runs on.
// Skipped when the venv already has that version.
import { existsSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { probe, run, StepError } from './run.mjs';

export const FOXGLOVE_SDK_VERSION = '0.30.3';

/** The venv's interpreter (also what the test helpers start the stand-in robot with). */
export const robotPython = (root) => join(root, '.venv-robot', 'bin', 'python');

const installedVersion = (python) =>
  existsSync(python) ? probe(python, ['-c', 'import importlib.metadata as m, foxglove; print(m.version("foxglove-sdk"))']) : null;

/** A Python 3.9+ to make the venv with (the SDK's wheels need 3.9 or newer). */
function systemPython() {
  for (const cmd of ['python3', 'python']) {
    const v = probe(cmd, ['-c', 'import sys; print("%d.%d" % sys.version_info[:2])']);
    if (v && Number(v.split('.')[0]) === 3 && Number(v.split('.')[1]) >= 9) return cmd;
  }
  throw new StepError('no Python 3.9 or newer found (python3): the stand-in robot needs it; install python3 and python3-venv');
}

export function robotLinkVenv(root) {
  const python = robotPython(root);
  const found = installedVersion(python);
  if (found === FOXGLOVE_SDK_VERSION) return `foxglove-sdk ${found} present`;
  const venv = join(root, '.venv-robot');
  rmSync(venv, { recursive: true, force: true });
  const made = run(systemPython(), ['-m', 'venv', venv], { capture: true, allowFailure: true });
  if (made.status !== 0)
    throw new StepError(`could not create ${venv} (on Debian: apt-get install python3-venv): ${(made.stderr || '').trim().split('\n').at(-1)}`);
  run(python, ['-m', 'pip', 'install', '--quiet', '--disable-pip-version-check', `foxglove-sdk==${FOXGLOVE_SDK_VERSION}`]);
  const now = installedVersion(python);
  if (now !== FOXGLOVE_SDK_VERSION) throw new StepError(`foxglove-sdk ${FOXGLOVE_SDK_VERSION} did not import after installing (found ${now ?? 'none'})`);
  return `installed foxglove-sdk ${now}`;
}

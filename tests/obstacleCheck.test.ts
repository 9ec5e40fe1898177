// The start-pose obstacle check on the real robots and the real wasm solver: the Kiosk's counter,
// placed for Pepper, cuts through a UR5 at its start pose and leaves Pepper alone.
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { obstacleHits, startPoseConfig } from '../src/program/obstacles';
import { parseProgram } from '../src/program/parseProgram';
import { solverLinkShapes } from '../src/robots/collision/solverShapes';
import { createHandler } from '../src/worker/handleMessage';
import type { FromSolver } from '../src/worker/protocol';
import { loadWasm, readRobotFile } from './helpers/wasm';

const root = new URL('../', import.meta.url);
const installed = (path: string) => existsSync(fileURLToPath(new URL(`robots/${path}`, root)));
const kiosk = parseProgram(readFileSync(fileURLToPath(new URL('public/examples/kiosk.brio.json', root)), 'utf8'));

async function hitsOn(dir: string, urdf: string) {
  if (!kiosk.ok) throw new Error('the Kiosk example does not parse');
  const linkShapes = solverLinkShapes(JSON.parse(readRobotFile(`${dir}/collision-shapes.json`)).shapes);
  const config = startPoseConfig(readRobotFile(urdf), linkShapes, kiosk.program.environment);
  // The inspector worker's request, as the studio's check sends it.
  const replies: FromSolver[] = [];
  const handler = createHandler(await loadWasm());
  handler.handle({ type: 'measureProximity', id: 1, config }, (m) => replies.push(m));
  handler.dispose();
  const [reply] = replies;
  if (reply?.type !== 'proximityMeasured') throw new Error(JSON.stringify(reply));
  return obstacleHits(kiosk.program.environment, reply.proximity);
}

describe('obstacles at the start pose (real solver)', () => {
  it.skipIf(!installed('ur5/urdf/ur5_robot.urdf'))('finds the Kiosk counter inside a UR5', async () => {
    const hits = await hitsOn('ur5', 'ur5/urdf/ur5_robot.urdf');
    expect(hits).toEqual([{ obstacle: 'counter', link: expect.stringMatching(/forearm|wrist/), depth: expect.any(Number) }]);
    expect(hits[0].depth).toBeGreaterThan(0.05);
  });

  it.skipIf(!installed('pepper/pepper.urdf'))('finds nothing on Pepper, the robot the counter was placed for', async () => {
    expect(await hitsOn('pepper', 'pepper/pepper.urdf')).toEqual([]);
  });
});

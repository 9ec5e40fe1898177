// Obstacles the robot is inside of, from the solver's proximity report (signed distances between
// each link and each world shape): after a robot change, the program's obstacles keep their world
// coordinates, so a counter placed for one robot can swallow another.
import type { ShapeSpec, SolverConfig, SolverState } from '../solver/types';
import type { ProgramIssue } from './validate';

/** An obstacle intersecting a link: `depth` metres of penetration (> 0). */
export type ObstacleHit = { obstacle: string; link: string; depth: number };

/** The deepest intersection of each world obstacle with the robot, in the program's order. */
export function obstacleHits(environment: ShapeSpec[], proximity: SolverState['proximity']): ObstacleHit[] {
  const out: ObstacleHit[] = [];
  for (const shape of environment) {
    if (shape.frame !== 'world') continue;
    let deepest: ObstacleHit | null = null;
    for (const p of proximity) {
      const link = p.shape2 === shape.name ? p.shape1 : p.shape1 === shape.name ? p.shape2 : null;
      if (link === null || p.distance >= 0) continue;
      if (!deepest || -p.distance > deepest.depth) deepest = { obstacle: shape.name, link, depth: -p.distance };
    }
    if (deepest) out.push(deepest);
  }
  return out;
}

/**
 * A solver that only measures: the robot at its start pose (no initial joints given, as when the
 * studio loads a new robot), its collision shapes and the world obstacles, one zero-weight
 * Collision Avoidance so nothing moves.
 */
export function startPoseConfig(urdf: string, linkShapes: ShapeSpec[], environment: ShapeSpec[]): SolverConfig {
  return {
    urdf,
    objectives: [{ name: 'obstacle check', kind: 'CollisionAvoidance', weight: 0 }],
    shapes: [...linkShapes, ...environment.filter((s) => s.frame === 'world')],
  };
}

const depthText = (m: number) => (m >= 0.01 ? `${(m * 100).toFixed(1)} cm` : `${(m * 1000).toFixed(0)} mm`);

/** One warning per intersecting obstacle, pointing at the obstacle. */
export function obstacleIssues(hits: ObstacleHit[], robotName: string): ProgramIssue[] {
  return hits.map((h) => ({
    severity: 'warning',
    code: 'obstacleIntersects',
    message: `obstacle “${h.obstacle}” intersects ${robotName} (${h.link}, ${depthText(h.depth)} deep) at its start pose: move the obstacle or the robot`,
    target: { kind: 'shape', name: h.obstacle },
  }));
}

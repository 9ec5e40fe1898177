// A program compiled for the robot it runs on: the robot's generated link collision shapes join
// the program's environment, and collision avoidance is on when there is anything to collide.
import { compileProgram, urdfHasCollision } from '../program/compile';
import type { CompiledProgram, Program } from '../program/types';
import { solverLinkShapes } from '../robots/collision/solverShapes';
import type { ShapeSpec } from '../solver/types';

export function compileForRobot(program: Program, robot: { urdf: string; linkShapes: ShapeSpec[] }): CompiledProgram {
  const compiled = compileProgram(program, { robotHasCollision: urdfHasCollision(robot.urdf) || robot.linkShapes.length > 0 });
  return { ...compiled, shapes: [...solverLinkShapes(robot.linkShapes), ...compiled.shapes] };
}

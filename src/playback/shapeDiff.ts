// Turns an edited list of environment shapes into the solver's shape updates: new names are added,
// missing ones deleted, a changed pose alone is a move, any other change is a delete + add.
import type { ShapeSpec, ShapeUpdate } from '../solver/types';

const geometry = ({ pose: _pose, ...rest }: ShapeSpec) => JSON.stringify(rest);

export function diffShapes(previous: ShapeSpec[], next: ShapeSpec[]): ShapeUpdate[] {
  const before = new Map(previous.map((s) => [s.name, s]));
  const after = new Map(next.map((s) => [s.name, s]));
  const updates: ShapeUpdate[] = [];
  for (const name of before.keys()) if (!after.has(name)) updates.push({ op: 'delete', name });
  for (const shape of next) {
    const old = before.get(shape.name);
    if (!old) updates.push({ op: 'add', shape });
    else if (geometry(old) !== geometry(shape)) updates.push({ op: 'delete', name: shape.name }, { op: 'add', shape });
    else if (JSON.stringify(old.pose) !== JSON.stringify(shape.pose)) updates.push({ op: 'move', name: shape.name, pose: shape.pose });
  }
  return updates;
}

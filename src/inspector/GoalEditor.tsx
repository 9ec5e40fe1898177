// Editors for every goal type. Units: metres; angles shown in degrees, stored in radians; rotations
// edited as roll/pitch/yaw degrees over the stored quaternion.
import { DEG, eulerToQuat, quatToEuler } from '../program/rotation';
import type { Goal, Quat, Vec3 } from '../solver/types';
import { NumberField } from '../ui/NumberField';
import { VectorField } from './VectorField';

/** How a goal's scalar, range or size numbers are shown: metres, or radians as degrees. */
export type Unit = { unit: string; scale: number; step: number };
export const METRES: Unit = { unit: 'm', scale: 1, step: 0.01 };
export const DEGREES: Unit = { unit: '°', scale: 1 / DEG, step: 1 };

const RPY: [string, string, string] = ['roll', 'pitch', 'yaw'];

function RotationField({ label, value, onCommit }: { label: string; value: Quat; onCommit: (q: Quat) => void }) {
  return <VectorField label={label} axes={RPY} value={quatToEuler(value)} unit="°" scale={1 / DEG} step={1} onCommit={(e) => onCommit(eulerToQuat(e))} />;
}

type Props = { goal: Goal; unit: Unit; onCommit: (goal: Goal) => void };

export function GoalEditor({ goal, unit, onCommit }: Props) {
  const nonNeg = { min: 0 };
  switch (goal.type) {
    case 'Translation':
      return <VectorField label="Position" value={goal.value} unit="m" onCommit={(value) => onCommit({ ...goal, value })} />;
    case 'Rotation':
      return <RotationField label="Rotation" value={goal.value} onCommit={(value) => onCommit({ ...goal, value })} />;
    case 'Scalar':
      return (
        <NumberField label="Value" value={goal.value} unit={unit.unit} scale={unit.scale} step={unit.step} onCommit={(value) => onCommit({ ...goal, value })} />
      );
    case 'Size':
      return (
        <VectorField
          label="Amplitude"
          value={goal.value}
          unit={unit.unit}
          scale={unit.scale}
          step={unit.step}
          rule={nonNeg}
          onCommit={(value: Vec3) => onCommit({ ...goal, value })}
        />
      );
    case 'Ellipse':
      return (
        <>
          <VectorField label="Centre" value={goal.translation} unit="m" onCommit={(translation) => onCommit({ ...goal, translation })} />
          <RotationField label="Ellipse rotation" value={goal.rotation} onCommit={(rotation) => onCommit({ ...goal, rotation })} />
          <VectorField label="Semi-axes" value={goal.size} unit="m" rule={nonNeg} onCommit={(s) => onCommit({ ...goal, size: s })} />
        </>
      );
    case 'RotationRange':
      return (
        <>
          <RotationField label="Centre rotation" value={goal.rotation} onCommit={(rotation) => onCommit({ ...goal, rotation })} />
          <NumberField
            label="Allowed angle"
            value={goal.delta}
            unit="°"
            scale={1 / DEG}
            step={1}
            rule={nonNeg}
            onCommit={(delta) => onCommit({ ...goal, delta })}
          />
        </>
      );
    case 'ScalarRange':
      return (
        <>
          <NumberField
            label="Centre"
            value={goal.value}
            unit={unit.unit}
            scale={unit.scale}
            step={unit.step}
            onCommit={(value) => onCommit({ ...goal, value })}
          />
          <NumberField
            label="Allowed range ±"
            value={goal.delta}
            unit={unit.unit}
            scale={unit.scale}
            step={unit.step}
            rule={nonNeg}
            onCommit={(delta) => onCommit({ ...goal, delta })}
          />
        </>
      );
  }
}

// A target orientation (Orientation Match; the centre of an Orientation Bounding): axes at the
// link, oriented as the goal, with a rotate gizmo. For a bounding goal a cone shows the allowed range.
import { TransformControls } from '@react-three/drei';
import { useFrame } from '@react-three/fiber';
import { useLayoutEffect, useState } from 'react';
import type * as THREE from 'three';
import type { Goal, Quat } from '../solver/types';
import { beginGesture, commitGesture, setGoal } from '../store/programActions';
import { linkWorld } from './linkWorld';

export function RotationGoal({ propertyId, link, rotation, delta }: { propertyId: string; link: string; rotation: Quat; delta?: number }) {
  const [handle, setHandle] = useState<THREE.Group | null>(null);
  useLayoutEffect(() => {
    handle?.quaternion.set(...rotation);
  }, [handle, rotation]);
  useFrame(() => {
    const world = linkWorld(link);
    if (handle && world) handle.position.set(...world.translation);
  });
  const onChange = () => {
    if (!handle) return;
    const q = handle.quaternion.toArray() as Quat;
    const goal: Goal = delta === undefined ? { type: 'Rotation', value: q } : { type: 'RotationRange', rotation: q, delta };
    setGoal(propertyId, goal);
  };
  return (
    <>
      <group ref={setHandle} name={`goal:${propertyId}`}>
        <axesHelper args={[0.14]} />
        {delta !== undefined && (
          <mesh position={[0, 0, 0.06]} rotation={[-Math.PI / 2, 0, 0]}>
            <coneGeometry args={[0.12 * Math.tan(Math.min(delta, 1.4)), 0.12, 24, 1, true]} />
            <meshStandardMaterial color="#60a5fa" transparent opacity={0.25} depthWrite={false} side={2} />
          </mesh>
        )}
      </group>
      {handle && <TransformControls onMouseDown={beginGesture} onMouseUp={commitGesture} object={handle} mode="rotate" size={0.7} onObjectChange={onChange} />}
    </>
  );
}

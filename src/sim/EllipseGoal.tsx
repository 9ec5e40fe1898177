// A bounding region (Position Bounding): a translucent ellipsoid with a gizmo to move, turn or
// resize it (the scene toolbar picks which).
import { TransformControls } from '@react-three/drei';
import { useLayoutEffect, useState } from 'react';
import type * as THREE from 'three';
import type { Quat, Vec3 } from '../solver/types';
import { beginGesture, commitGesture, setGoal } from '../store/programActions';
import { useSceneStore } from './sceneStore';

type Ellipse = { translation: Vec3; rotation: Quat; size: Vec3 };

export function EllipseGoal({ propertyId, goal }: { propertyId: string; goal: Ellipse }) {
  const [solid, setSolid] = useState<THREE.Mesh | null>(null);
  const mode = useSceneStore((s) => s.gizmoMode);
  useLayoutEffect(() => {
    if (!solid) return;
    solid.position.set(...goal.translation);
    solid.quaternion.set(...goal.rotation);
    solid.scale.set(...(goal.size.map((v) => Math.max(v, 1e-3)) as Vec3));
  }, [solid, goal]);
  const write = () => {
    if (!solid) return;
    setGoal(propertyId, {
      type: 'Ellipse',
      translation: solid.position.toArray() as Vec3,
      rotation: solid.quaternion.toArray() as Quat,
      size: solid.scale.toArray().map((v) => Math.max(Math.abs(v), 0.005)) as Vec3,
    });
  };
  return (
    <>
      <mesh ref={setSolid} name={`goal:${propertyId}`} renderOrder={3}>
        <sphereGeometry args={[1, 40, 24]} />
        <meshStandardMaterial color="#34d399" transparent opacity={0.18} depthWrite={false} />
      </mesh>
      {solid && <TransformControls onMouseDown={beginGesture} onMouseUp={commitGesture} object={solid} mode={mode} size={0.7} onObjectChange={write} />}
    </>
  );
}

// A joint goal (Joint Match, Joint Bounding): an arc on the joint over its range, the goal as a
// handle to drag around the axis (and the bounded band for a range), the joint's current angle as a tick.
import { useFrame, useThree, type ThreeEvent } from '@react-three/fiber';
import { useMemo, useRef, useState } from 'react';
import * as THREE from 'three';
import type { JointInfo } from '../solver/types';
import { liveStore } from '../store/liveStore';
import { beginGesture, endGesture, setGoal } from './goalEdit';
import { linkWorld } from './linkWorld';

const RADIUS = 0.11;

function arcPoints(from: number, to: number, steps = 48): THREE.Vector3[] {
  return Array.from({ length: steps + 1 }, (_, i) => {
    const a = from + ((to - from) * i) / steps;
    return new THREE.Vector3(Math.cos(a) * RADIUS, Math.sin(a) * RADIUS, 0);
  });
}

type Props = { propertyId: string; joint: JointInfo; axis: [number, number, number]; value: number; delta?: number };

export function JointArc({ propertyId, joint, axis, value, delta }: Props) {
  const frame = useRef<THREE.Group>(null);
  const tick = useRef<THREE.Mesh>(null);
  const [dragging, setDragging] = useState(false);
  const controls = useThree((s) => s.controls) as { enabled: boolean } | null;
  const lower = joint.lower ?? -Math.PI;
  const upper = joint.upper ?? Math.PI;
  // The arc lies in the plane normal to the axis, drawn in a frame whose Z is the axis.
  const toAxis = useMemo(() => new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), new THREE.Vector3(...axis)), [axis]);
  const range = useMemo(() => new THREE.BufferGeometry().setFromPoints(arcPoints(lower, upper)), [lower, upper]);
  const band = useMemo(
    () => (delta === undefined ? null : new THREE.BufferGeometry().setFromPoints(arcPoints(Math.max(lower, value - delta), Math.min(upper, value + delta)))),
    [delta, value, lower, upper],
  );

  // Place the arc at the joint in its zero-angle frame: child link pose × rotation(axis, −q).
  useFrame(() => {
    const world = linkWorld(joint.child);
    const live = liveStore.getState();
    const q = live.jointValues[live.jointNames.indexOf(joint.name)] ?? 0;
    if (!frame.current || !world) return;
    frame.current.position.set(...world.translation);
    const undo = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis), -q);
    frame.current.quaternion.set(...world.rotation).multiply(undo).multiply(toAxis);
    tick.current?.position.set(Math.cos(q) * RADIUS, Math.sin(q) * RADIUS, 0);
  });

  const plane = useMemo(() => new THREE.Plane(), []);
  const angleAt = (ray: THREE.Ray): number | null => {
    const g = frame.current;
    if (!g) return null;
    const normal = new THREE.Vector3(0, 0, 1).applyQuaternion(g.getWorldQuaternion(new THREE.Quaternion()));
    plane.setFromNormalAndCoplanarPoint(normal, g.getWorldPosition(new THREE.Vector3()));
    const hit = ray.intersectPlane(plane, new THREE.Vector3());
    if (!hit) return null;
    const local = g.worldToLocal(hit);
    return Math.min(upper, Math.max(lower, Math.atan2(local.y, local.x)));
  };
  const write = (a: number) => setGoal(propertyId, delta === undefined ? { type: 'Scalar', value: a } : { type: 'ScalarRange', value: a, delta });
  const down = (e: ThreeEvent<PointerEvent>) => {
    e.stopPropagation();
    (e.target as Element).setPointerCapture?.(e.pointerId);
    if (controls) controls.enabled = false;
    beginGesture();
    setDragging(true);
  };
  const move = (e: ThreeEvent<PointerEvent>) => {
    if (!dragging) return;
    const a = angleAt(e.ray);
    if (a !== null) write(a);
  };
  const up = (e: ThreeEvent<PointerEvent>) => {
    (e.target as Element).releasePointerCapture?.(e.pointerId);
    if (controls) controls.enabled = true;
    if (dragging) endGesture();
    setDragging(false);
  };

  return (
    <group ref={frame} name={`goal:${propertyId}`}>
      <lineSegments geometry={range}>
        <lineBasicMaterial color="#94a3b8" />
      </lineSegments>
      {band && (
        <line>
          <primitive object={band} attach="geometry" />
          <lineBasicMaterial color="#34d399" linewidth={3} />
        </line>
      )}
      <mesh ref={tick}>
        <sphereGeometry args={[0.008, 12, 8]} />
        <meshBasicMaterial color="#e5e7eb" />
      </mesh>
      <mesh position={[Math.cos(value) * RADIUS, Math.sin(value) * RADIUS, 0]} onPointerDown={down} onPointerMove={move} onPointerUp={up}>
        <sphereGeometry args={[dragging ? 0.02 : 0.016, 16, 12]} />
        <meshStandardMaterial color="#f59e0b" emissive="#b45309" />
      </mesh>
    </group>
  );
}

// A joint goal (Joint Match, Joint Bounding): an arc on the joint over its range, the goal as a
// handle to drag around the axis (and the bounded band for a range), the joint's current angle as a
// tick. Drawn over the robot so the joint's own links never hide it.
import { useFrame, useThree, type ThreeEvent } from '@react-three/fiber';
import { useEffect, useMemo, useRef, useState, type RefObject } from 'react';
import * as THREE from 'three';
import type { JointInfo } from '../solver/types';
import { liveStore } from '../store/liveStore';
import { beginGesture, commitGesture, setGoal } from '../store/programActions';
import { linkWorld } from './linkWorld';

const RADIUS = 0.11;

/** A tube along the arc from angle `from` to `to` (radians) in the XY plane. */
function arcGeometry(from: number, to: number, tube: number): THREE.BufferGeometry {
  const span = Math.max(1e-3, to - from);
  return new THREE.TorusGeometry(RADIUS, tube, 6, Math.max(8, Math.ceil(span * 24)), span).rotateZ(from);
}

type Props = { propertyId: string; joint: JointInfo; axis: [number, number, number]; value: number; delta?: number };
type Controls = { enabled: boolean } | null;

export function JointArc({ propertyId, joint, axis, value, delta }: Props) {
  const frame = useRef<THREE.Group>(null);
  const tick = useRef<THREE.Mesh>(null);
  const lower = joint.lower ?? -Math.PI;
  const upper = joint.upper ?? Math.PI;
  // The arc lies in the plane normal to the axis, drawn in a frame whose Z is the axis.
  const toAxis = useMemo(() => new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), new THREE.Vector3(...axis)), [axis]);
  const range = useMemo(() => arcGeometry(lower, upper, 0.0025), [lower, upper]);
  const band = useMemo(
    () => (delta === undefined ? null : arcGeometry(Math.max(lower, value - delta), Math.min(upper, value + delta), 0.006)),
    [delta, value, lower, upper],
  );
  useEffect(() => () => range.dispose(), [range]);
  useEffect(() => () => band?.dispose(), [band]);
  useFollowJoint(frame, tick, joint, axis, toAxis);
  const write = (a: number) => setGoal(propertyId, delta === undefined ? { type: 'Scalar', value: a } : { type: 'ScalarRange', value: a, delta });
  const { dragging, down, move, up } = useArcDrag(frame, lower, upper, write);

  return (
    <group ref={frame} name={`goal:${propertyId}`}>
      <mesh geometry={range} renderOrder={6}>
        <meshBasicMaterial color="#cbd5e1" depthTest={false} transparent opacity={0.9} />
      </mesh>
      {band && (
        <mesh geometry={band} renderOrder={6}>
          <meshBasicMaterial color="#34d399" depthTest={false} transparent opacity={0.8} />
        </mesh>
      )}
      <mesh ref={tick} renderOrder={7}>
        <sphereGeometry args={[0.009, 12, 8]} />
        <meshBasicMaterial color="#e5e7eb" depthTest={false} transparent />
      </mesh>
      <mesh position={[Math.cos(value) * RADIUS, Math.sin(value) * RADIUS, 0]} renderOrder={8} onPointerDown={down} onPointerMove={move} onPointerUp={up}>
        <sphereGeometry args={[dragging ? 0.02 : 0.016, 16, 12]} />
        <meshBasicMaterial color="#f59e0b" depthTest={false} transparent />
      </mesh>
    </group>
  );
}

/** Places the arc at the joint in its zero-angle frame every frame (child link pose × rotation(axis, −q)), the tick at q. */
function useFollowJoint(
  frame: RefObject<THREE.Group | null>,
  tick: RefObject<THREE.Mesh | null>,
  joint: JointInfo,
  axis: Props['axis'],
  toAxis: THREE.Quaternion,
) {
  useFrame(() => {
    const world = linkWorld(joint.child);
    const live = liveStore.getState();
    const q = live.jointValues[live.jointNames.indexOf(joint.name)] ?? 0;
    if (!frame.current || !world) return;
    frame.current.position.set(...world.translation);
    const undo = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(...axis), -q);
    frame.current.quaternion
      .set(...world.rotation)
      .multiply(undo)
      .multiply(toAxis);
    tick.current?.position.set(Math.cos(q) * RADIUS, Math.sin(q) * RADIUS, 0);
  });
}

/** The orbit controls are a three.js object, switched off while the handle is dragged. */
function setOrbiting(controls: Controls, on: boolean) {
  if (controls) controls.enabled = on;
}

/** Dragging the handle around the axis: the angle under the pointer, within the joint's range, is written as it moves; one drag is one undo step. */
function useArcDrag(frame: RefObject<THREE.Group | null>, lower: number, upper: number, write: (angle: number) => void) {
  const [dragging, setDragging] = useState(false);
  const controls = useThree((s) => s.controls) as Controls;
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
  const down = (e: ThreeEvent<PointerEvent>) => {
    e.stopPropagation();
    (e.target as Element).setPointerCapture?.(e.pointerId);
    setOrbiting(controls, false);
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
    setOrbiting(controls, true);
    if (dragging) commitGesture();
    setDragging(false);
  };
  return { dragging, down, move, up };
}

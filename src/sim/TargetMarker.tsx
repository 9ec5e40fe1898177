// A small sphere where the active position goal is.
import { useFrame } from '@react-three/fiber';
import { useRef } from 'react';
import type { Mesh } from 'three';
import { liveStore } from '../store/liveStore';

export function TargetMarker() {
  const ref = useRef<Mesh>(null);
  useFrame(() => {
    const target = liveStore.getState().target;
    if (!ref.current) return;
    ref.current.visible = target !== null;
    if (target) ref.current.position.set(target[0], target[1], target[2]);
  });
  return (
    <mesh ref={ref} visible={false}>
      <sphereGeometry args={[0.025, 24, 16]} />
      <meshStandardMaterial color="#f59e0b" emissive="#b45309" />
    </mesh>
  );
}

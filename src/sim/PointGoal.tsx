// A target point (Position Match, Center of Mass): a marker with a translate gizmo.
import { TransformControls } from '@react-three/drei';
import { useLayoutEffect, useState } from 'react';
import type * as THREE from 'three';
import type { Vec3 } from '../solver/types';
import { beginGesture, commitGesture, setGoal } from '../store/programActions';

export function PointGoal({ propertyId, value }: { propertyId: string; value: Vec3 }) {
  const [marker, setMarker] = useState<THREE.Mesh | null>(null);
  useLayoutEffect(() => {
    marker?.position.set(...value);
  }, [marker, value]);
  return (
    <>
      <mesh ref={setMarker} name={`goal:${propertyId}`}>
        <sphereGeometry args={[0.022, 24, 16]} />
        <meshStandardMaterial color="#f59e0b" emissive="#b45309" />
      </mesh>
      {marker && (
        <TransformControls
          onMouseDown={beginGesture}
          onMouseUp={commitGesture}
          object={marker}
          mode="translate"
          size={0.75}
          onObjectChange={() => setGoal(propertyId, { type: 'Translation', value: marker.position.toArray() as Vec3 })}
        />
      )}
    </>
  );
}

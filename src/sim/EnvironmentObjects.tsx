// The program's environment objects in the scene: click one to select it, then move, rotate or
// resize it with the gizmo. Every change goes through the program's actions (undoable; a drag is one
// step) and so reaches the solver as shape updates.
import { TransformControls } from '@react-three/drei';
import { useFrame, type ThreeEvent } from '@react-three/fiber';
import { useLayoutEffect, useMemo, useRef, useState } from 'react';
import * as THREE from 'three';
import { liveStore } from '../store/liveStore';
import { useProgramStore } from '../store/programStore';
import type { ShapeSpec, Vec3 } from '../solver/types';
import { beginGesture, commitGesture, moveObstacle, resizeObstacle } from '../store/programActions';
import { useSceneStore } from './sceneStore';
import { shapeGeometry } from './shapeMesh';

const material = new THREE.MeshStandardMaterial({ color: 0xd97706, roughness: 0.6, transparent: true, opacity: 0.78 });
const selectedMaterial = new THREE.MeshStandardMaterial({ color: 0xfbbf24, emissive: 0x92400e, roughness: 0.5, transparent: true, opacity: 0.85 });

export function EnvironmentObjects() {
  const shapes = useProgramStore((s) => s.program.environment);
  const selected = useSceneStore((s) => s.selectedShape);
  return (
    <group name="environment">
      {shapes.map((s) => (
        <EnvironmentObject key={s.name} shape={s} selected={s.name === selected} />
      ))}
    </group>
  );
}

function EnvironmentObject({ shape, selected }: { shape: ShapeSpec; selected: boolean }) {
  const [mesh, setMesh] = useState<THREE.Mesh | null>(null);
  const mode = useSceneStore((s) => s.gizmoMode);
  const select = useSceneStore((s) => s.selectShape);
  const { pose: _pose, ...dims } = shape;
  const dimsKey = JSON.stringify(dims);
  // eslint-disable-next-line react-hooks/exhaustive-deps -- rebuilt only when the dimensions change
  const geometry = useMemo(() => shapeGeometry(shape), [dimsKey]);
  useLayoutEffect(() => () => geometry.dispose(), [geometry]);
  const attached = shape.frame !== 'world';

  useLayoutEffect(() => {
    if (!mesh || attached) return;
    mesh.position.set(...shape.pose.translation);
    mesh.quaternion.set(...shape.pose.rotation);
    mesh.scale.set(1, 1, 1);
  }, [mesh, attached, shape.pose]);

  // A shape attached to a link follows that link's solved pose.
  const local = useRef(new THREE.Matrix4());
  useFrame(() => {
    if (!mesh || !attached) return;
    const frame = liveStore.getState().lastState?.frames.find((f) => f.link === shape.frame);
    if (!frame) return;
    local.current.compose(new THREE.Vector3(...shape.pose.translation), new THREE.Quaternion(...shape.pose.rotation), new THREE.Vector3(1, 1, 1));
    const world = new THREE.Matrix4().compose(
      new THREE.Vector3(...frame.world.translation),
      new THREE.Quaternion(...frame.world.rotation),
      new THREE.Vector3(1, 1, 1),
    );
    world.multiply(local.current).decompose(mesh.position, mesh.quaternion, mesh.scale);
  });

  const onChange = () => {
    if (!mesh || mode === 'scale') return;
    const pose = { translation: mesh.position.toArray() as Vec3, rotation: mesh.quaternion.toArray() as [number, number, number, number] };
    moveObstacle(shape.name, pose);
  };
  const onRelease = () => {
    if (mesh && mode === 'scale') {
      const factor = mesh.scale.toArray() as Vec3;
      mesh.scale.set(1, 1, 1);
      resizeObstacle(shape.name, factor);
    }
    commitGesture();
  };
  const onClick = (e: ThreeEvent<MouseEvent>) => {
    e.stopPropagation();
    select(shape.name);
  };

  return (
    <>
      <mesh
        ref={setMesh}
        name={`environment:${shape.name}`}
        geometry={geometry}
        material={selected ? selectedMaterial : material}
        onClick={onClick}
        userData={{ environment: shape.name }}
      />
      {selected && mesh && !attached && (
        <TransformControls object={mesh} mode={mode} size={0.7} onObjectChange={onChange} onMouseDown={beginGesture} onMouseUp={onRelease} />
      )}
    </>
  );
}

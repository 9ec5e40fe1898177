// The collision view: the solver's collision model (URDF primitives and generated link shapes),
// translucent over the visuals, attached to the links so it follows the pose.
import { useEffect } from 'react';
import * as THREE from 'three';
import type { URDFRobot } from 'urdf-loader';
import { robotCollisionShapes } from '../robots/collision/urdfPrimitives';
import { useRobotStore } from '../store/robotStore';
import { shapeMesh } from './shapeMesh';

export function CollisionModel({ robot }: { robot: URDFRobot }) {
  const urdf = useRobotStore((s) => s.urdf);
  const linkShapes = useRobotStore((s) => s.linkShapes);
  useEffect(() => {
    if (!urdf) return;
    const material = new THREE.MeshStandardMaterial({
      color: 0x38bdf8,
      emissive: 0x0c4a6e,
      transparent: true,
      opacity: 0.38,
      depthWrite: false,
      roughness: 0.8,
    });
    const edges = new THREE.LineBasicMaterial({ color: 0x7dd3fc, transparent: true, opacity: 0.55 });
    const added: THREE.Object3D[] = [];
    for (const shape of robotCollisionShapes(urdf, linkShapes)) {
      const link = robot.links[shape.frame];
      if (!link) continue;
      const mesh = shapeMesh(shape, material);
      mesh.renderOrder = 2;
      mesh.add(new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 25), edges));
      mesh.userData.collisionView = true;
      link.add(mesh);
      added.push(mesh);
    }
    return () => {
      for (const m of added) {
        m.removeFromParent();
        m.traverse((o) => (o as THREE.Mesh).geometry?.dispose());
      }
      material.dispose();
      edges.dispose();
    };
  }, [robot, urdf, linkShapes]);
  return null;
}

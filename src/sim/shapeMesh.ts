// A solver ShapeSpec (box, sphere, cylinder, capsule, convex hull) as a three.js mesh placed by its
// pose in its frame. Cylinders and capsules run along local Z, as in URDF and the solver.
import * as THREE from 'three';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';
import type { ShapeSpec } from '../solver/types';

const Y_TO_Z = new THREE.Matrix4().makeRotationX(Math.PI / 2);

export function shapeGeometry(shape: ShapeSpec): THREE.BufferGeometry {
  switch (shape.type) {
    case 'Box':
      return new THREE.BoxGeometry(...shape.size);
    case 'Sphere':
      return new THREE.SphereGeometry(shape.radius, 20, 14);
    case 'Cylinder':
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24).applyMatrix4(Y_TO_Z);
    case 'Capsule':
      return new THREE.CapsuleGeometry(shape.radius, shape.length, 6, 16).applyMatrix4(Y_TO_Z);
    case 'ConvexHull':
      return new ConvexGeometry(shape.points.map((p) => new THREE.Vector3(...p)));
  }
}

export function shapeMesh(shape: ShapeSpec, material: THREE.Material): THREE.Mesh {
  const mesh = new THREE.Mesh(shapeGeometry(shape), material);
  mesh.name = shape.name;
  mesh.position.set(...shape.pose.translation);
  mesh.quaternion.set(...shape.pose.rotation);
  return mesh;
}

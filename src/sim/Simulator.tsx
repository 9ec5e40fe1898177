// The 3D view: Z-up world, grid floor, lights, orbit controls, the robot, environment objects,
// the selected property's goal gizmo, proximity lines; over it the scene toolbar and event buttons.
import { Grid, OrbitControls } from '@react-three/drei';
import { Canvas } from '@react-three/fiber';
import * as THREE from 'three';
import { GhostRobot } from './GhostRobot';
import { EventButtons } from '../playback/ui/EventButtons';
import { DrawOnChange } from './DrawOnChange';
import { EnvironmentObjects } from './EnvironmentObjects';
import { ExposeProjection } from './ExposeProjection';
import { GoalGizmos } from './GoalGizmos';
import { ProximityLines } from './ProximityLines';
import { RenderRate } from './RenderRate';
import { RobotView } from './RobotView';
import { SceneToolbar } from './SceneToolbar';
import { useSceneStore } from './sceneStore';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

export function Simulator() {
  const showProximity = useSceneStore((s) => s.showProximity);
  const selectShape = useSceneStore((s) => s.selectShape);
  return (
    <div className="simulator" data-testid="simulator" role="region" aria-label="Robot simulator">
      <Canvas
        frameloop="demand"
        onPointerMissed={() => selectShape(null)}
        gl={{ preserveDrawingBuffer: true, antialias: true }}
        dpr={[1, 1.5]}
        camera={{ position: [1.5, 1.1, 1.0], up: [0, 0, 1], fov: 45, near: 0.01, far: 50 }}
      >
        <color attach="background" args={['#1d2330']} />
        <hemisphereLight args={['#f3f4f6', '#374151', 1.6]} />
        <directionalLight position={[2, 1.5, 3]} intensity={2.2} />
        <directionalLight position={[-2, -1, 1.5]} intensity={0.6} />
        <Grid
          rotation={[Math.PI / 2, 0, 0]}
          args={[10, 10]}
          cellSize={0.1}
          sectionSize={0.5}
          cellColor="#3b4456"
          sectionColor="#5b6780"
          fadeDistance={9}
          infiniteGrid
        />
        <axesHelper args={[0.15]} />
        <RobotView />
        <GhostRobot />
        <EnvironmentObjects />
        <GoalGizmos />
        {showProximity && <ProximityLines />}
        <OrbitControls makeDefault target={[0.2, 0, 0.4]} />
        <ExposeProjection />
        <RenderRate />
        <DrawOnChange />
      </Canvas>
      <SceneToolbar />
      <EventButtons />
    </div>
  );
}

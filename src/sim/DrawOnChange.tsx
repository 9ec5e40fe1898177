// The 3D view draws on demand (the Canvas's frameloop "demand"): a frame is drawn when something
// visible changed, not 60 times a second while the robot stands still. A still robot then costs no
// drawing, which leaves the main thread to the rest of the studio (with software WebGL one frame
// takes 50-200 ms). React changes to scene objects and the orbit controls ask for frames
// themselves; this asks for the others: a solved frame that moves the robot (or lists proximity
// pairs, when they are shown), the robot link's feedback (the ghost), and meshes arriving.
import { useThree } from '@react-three/fiber';
import { useEffect } from 'react';
import { feedbackStore } from '../link/linkStore';
import { liveStore } from '../store/liveStore';
import { useRobotStore } from '../store/robotStore';
import { movedBetween } from './movedBetween';
import { useSceneStore } from './sceneStore';

export function DrawOnChange() {
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => {
    const draw = () => invalidate();
    const unsubscribe = [
      liveStore.subscribe((s, prev) => (s.jointNames !== prev.jointNames || movedBetween(prev.lastState, s.lastState)) && draw()),
      feedbackStore.subscribe(draw),
      useRobotStore.subscribe(draw),
      useSceneStore.subscribe(draw),
    ];
    return () => unsubscribe.forEach((u) => u());
  }, [invalidate]);
  return null;
}

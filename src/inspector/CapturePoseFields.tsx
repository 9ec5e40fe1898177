// "Use current pose" in a state's inspector (keyframing, as in the paper's Cobot example): the
// robot's solved pose becomes the state's goals, either every actuated joint or one link's pose.
import { useState } from 'react';
import type { ProgramState } from '../program/types';
import { captureCurrentPose, robotNames } from '../store/programActions';
import { useRobotStore } from '../store/robotStore';
import { NamePicker } from './NamePicker';

export function CapturePoseFields({ state }: { state: ProgramState }) {
  const info = useRobotStore((s) => s.info);
  const endEffector = useRobotStore((s) => s.endEffector);
  const [picked, setPicked] = useState<string | null>(null);
  const names = robotNames();
  const link = picked !== null && names.links.includes(picked) ? picked : endEffector;
  return (
    <fieldset className="capture-pose" aria-label="Use current pose">
      <legend>Use current pose</legend>
      <p className="hint">Make the robot’s pose as shown the goals of {state.name} (one Undo step).</p>
      <div className="button-row">
        <button
          type="button"
          disabled={!info}
          onClick={() => captureCurrentPose(state.id, { joints: true })}
          title="A Joint Match for every actuated joint, at its current value"
        >
          Capture all joints
        </button>
      </div>
      <NamePicker label="Capture link" value={link} options={names.links} loading={!info} onPick={setPicked} />
      <div className="button-row">
        <button
          type="button"
          disabled={!info || !link}
          onClick={() => captureCurrentPose(state.id, { link })}
          title={`A Position Match and an Orientation Match of ${link} at its current pose`}
        >
          Capture {link || 'link'} pose
        </button>
      </div>
    </fieldset>
  );
}

// The top bar's robot control: shows the robot in use and opens the robot dialog.
import { lazy, Suspense, useState } from 'react';
import { Loading } from '../../ui/Loading';
import { useRobotStore } from '../../store/robotStore';
import './robots.css';

// The dialog (presets, URDF editor, file loading with its zip reader) is its own chunk.
const RobotDialog = lazy(() => import('./RobotDialog').then((m) => ({ default: m.RobotDialog })));

export function RobotButton() {
  const [open, setOpen] = useState(false);
  const name = useRobotStore((s) => s.name);
  const loading = useRobotStore((s) => s.loading);
  return (
    <>
      <button type="button" className="robot-button" aria-haspopup="dialog" onClick={() => setOpen(true)}>
        Robot: {name || '…'}
        {loading ? ' (loading)' : ''}
      </button>
      {open && (
        <Suspense fallback={<Loading what="the robot dialog" overlay />}>
          <RobotDialog onClose={() => setOpen(false)} />
        </Suspense>
      )}
    </>
  );
}

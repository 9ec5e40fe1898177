// The top bar's robot control: shows the robot in use and opens the robot dialog.
import { useState } from 'react';
import { useRobotStore } from '../../store/robotStore';
import { RobotDialog } from './RobotDialog';
import './robots.css';

// The dialog is in the first chunk (a few KB): a click opens it in the same frame, with no loading
// step that could be lost. Its zip reader loads when a file is opened.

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
      {open && <RobotDialog onClose={() => setOpen(false)} />}
    </>
  );
}

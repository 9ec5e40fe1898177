// Program settings: the liveliness seed (the robot and root bounds live in the Robot dialog).
import { NumberField } from '../ui/NumberField';
import { setSeed } from '../store/documentActions';
import { useProgramStore } from '../store/programStore';
import { Modal } from '../ui/Modal';

export function SettingsDialog({ onClose }: { onClose: () => void }) {
  const program = useProgramStore((s) => s.program);
  return (
    <Modal title="Program settings" onClose={onClose}>
      <NumberField label="Liveliness seed" value={program.settings.seed} step={1} rule={{ min: 0 }} onCommit={setSeed} />
      <p className="hint">Same program and seed: same motion. The robot and its base bounds are set in the Robot dialog.</p>
    </Modal>
  );
}

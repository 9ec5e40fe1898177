// Program settings: the liveliness seed (the robot and root bounds live in the Robot dialog).
import { NumberField } from '../ui/NumberField';
import type { Program } from '../program/types';
import { useProgramStore } from '../store/programStore';
import { Modal } from '../ui/Modal';

export function SettingsDialog({ onClose }: { onClose: () => void }) {
  const program = useProgramStore((s) => s.program);
  const apply = (next: Program, key: string) => useProgramStore.getState().apply(next, key);
  return (
    <Modal title="Program settings" onClose={onClose} >
      <NumberField label="Liveliness seed" value={program.settings.seed} step={1} rule={{ min: 0 }} onCommit={(seed) => apply({ ...useProgramStore.getState().program, settings: { seed: Math.round(seed) } }, 'seed')} />
      <p className="hint">Same program and seed: same motion. The robot and its base bounds are set in the Robot dialog.</p>
    </Modal>
  );
}

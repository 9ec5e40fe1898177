// The preset robots as a radio group; picking one sets the program's robot.
import { ROBOT_PRESETS } from '../catalog';

export function PresetPicker({ current, onPick }: { current: string | null; onPick: (id: string) => void }) {
  return (
    <div className="preset-list" role="radiogroup" aria-label="Robot presets">
      {ROBOT_PRESETS.map((p) => (
        <button key={p.id} type="button" role="radio" aria-label={p.name} aria-checked={current === p.id} className="preset" onClick={() => onPick(p.id)}>
          {p.name}
          <small>
            {p.package}
            {p.visuals === 'primitives' ? ' · fitted shapes (meshes not licensed)' : ''}
          </small>
        </button>
      ))}
    </div>
  );
}

// The block picker: Structures and the Behavior Properties by category, searchable. Drag a block
// onto the canvas or into a state; or press it (click / Enter) to add it to the selected state.
import { useMemo, useState } from 'react';
import { writeBlock, type Block } from '../editor/blockDrag';
import { BEHAVIOR_LIST, CATEGORIES, CATEGORY_STYLE } from '../program/behaviors';
import { placeBlock } from './placeBlock';

type Entry = { block: Block; label: string; description: string; color: string; icon: string };

const STRUCTURES: Entry[] = [
  { block: { type: 'structure', structure: 'state' }, label: 'State', description: 'A behaviour the robot holds', color: '#f59e0b', icon: '▭' },
  { block: { type: 'structure', structure: 'group' }, label: 'Group', description: 'Properties sharing a priority', color: '#a3a3a3', icon: '▣' },
  { block: { type: 'structure', structure: 'powerOn' }, label: 'Power On', description: 'Where the program starts (one)', color: '#22c55e', icon: '▶' },
  { block: { type: 'structure', structure: 'powerOff' }, label: 'Power Off', description: 'Where the program ends', color: '#ef4444', icon: '■' },
];

const SECTIONS: { title: string; entries: Entry[] }[] = [
  { title: 'Structures', entries: STRUCTURES },
  ...CATEGORIES.map((c) => ({
    title: c,
    entries: BEHAVIOR_LIST.filter((b) => b.category === c).map((b) => ({
      block: { type: 'behavior', kind: b.kind } as Block,
      label: b.label,
      description: b.description,
      color: CATEGORY_STYLE[c].color,
      icon: CATEGORY_STYLE[c].icon,
    })),
  })),
];

export function BlockPicker() {
  const [query, setQuery] = useState('');
  const sections = useMemo(() => {
    const q = query.trim().toLowerCase();
    if (!q) return SECTIONS;
    return SECTIONS.map((s) => ({ ...s, entries: s.entries.filter((e) => `${e.label} ${e.description} ${s.title}`.toLowerCase().includes(q)) })).filter(
      (s) => s.entries.length > 0,
    );
  }, [query]);

  return (
    <nav className="block-picker" aria-label="Block picker">
      <input
        className="picker-search"
        type="search"
        placeholder="Search blocks…"
        aria-label="Search blocks"
        value={query}
        onChange={(e) => setQuery(e.target.value)}
      />
      <div className="picker-sections">
        {sections.length === 0 && <p className="hint">No block matches “{query}”.</p>}
        {sections.map((s) => (
          <section key={s.title} aria-label={s.title}>
            <h3>{s.title}</h3>
            <ul>
              {s.entries.map((e) => (
                <li key={e.label}>
                  <button
                    type="button"
                    className="block"
                    draggable
                    style={{ ['--block-color' as string]: e.color }}
                    aria-label={`${e.label} block`}
                    aria-description={`${e.description}. Press to add it to the selected state, or drag it.`}
                    onDragStart={(ev) => writeBlock(ev, e.block)}
                    onClick={() => placeBlock(e.block)}
                  >
                    <span className="block-icon" aria-hidden="true">
                      {e.icon}
                    </span>
                    <span className="block-text">
                      <span className="block-label">{e.label}</span>
                      <span className="block-description">{e.description}</span>
                    </span>
                  </button>
                </li>
              ))}
            </ul>
          </section>
        ))}
      </div>
    </nav>
  );
}

// The inspector for one Behavior Property: name, parameters (robot-fed pickers), goal, weight
// (inferred, override, mute), order and delete.
import { BEHAVIORS, CATEGORY_STYLE } from '../program/behaviors';
import type { PropertyItem } from '../program/types';
import { formatWeight } from '../program/weights';
import { editItem, robotNames } from '../store/programActions';
import { useRobotStore } from '../store/robotStore';
import type { ObjectiveKind } from '../solver/types';
import { GoalEditor } from './GoalEditor';
import { ItemOrderButtons } from './ItemOrderButtons';
import { NamePicker } from './NamePicker';
import { NumberField } from '../ui/NumberField';
import { TextField } from './TextField';
import { goalUnit } from './units';

type Props = { property: PropertyItem; inferred: number };

export function PropertyFields({ property, inferred }: Props) {
  const info = useRobotStore((s) => s.info);
  const loading = info === null;
  const names = robotNames();
  const behavior = BEHAVIORS[property.behavior.kind];
  const params = property.behavior as unknown as Record<string, unknown>;
  const edit = (patch: Parameters<typeof editItem>[1], key?: string) => editItem(property.id, patch, key);
  const setParam = (key: string, value: unknown, coalesce = false) =>
    edit({ behavior: { ...property.behavior, [key]: value } as ObjectiveKind }, coalesce ? key : undefined);
  const style = CATEGORY_STYLE[behavior.category];

  return (
    <section className="inspector-section" aria-label={`Property ${property.name}`}>
      <header className="inspector-title">
        <span className="category-chip" style={{ background: style.color }} aria-hidden="true">
          {style.icon}
        </span>
        <div>
          <h2 title={behavior.label}>{behavior.label}</h2>
          <p className="hint">
            {behavior.category} · {behavior.description}
          </p>
        </div>
      </header>
      <TextField label="Name" value={property.name} onCommit={(name) => edit({ name }, 'name')} />
      {behavior.params.map((p) => {
        if (p.type === 'link')
          return (
            <NamePicker
              key={p.key}
              label={p.label}
              value={String(params[p.key] ?? '')}
              options={names.links}
              loading={loading}
              onPick={(v) => setParam(p.key, v)}
            />
          );
        if (p.type === 'joint')
          return (
            <NamePicker
              key={p.key}
              label={p.label}
              value={String(params[p.key] ?? '')}
              options={names.joints}
              loading={loading}
              onPick={(v) => setParam(p.key, v)}
            />
          );
        if (p.type === 'frequency')
          return (
            <NumberField
              key={p.key}
              label={p.label}
              value={Number(params[p.key])}
              unit="Hz"
              step={0.05}
              rule={{ min: 0, minExclusive: true }}
              onCommit={(v) => setParam(p.key, v, true)}
            />
          );
        return (
          <label key={p.key} className="field checkbox-field">
            <input type="checkbox" checked={params[p.key] !== false} onChange={(e) => setParam(p.key, e.target.checked)} />
            <span>{p.label}</span>
          </label>
        );
      })}
      {property.goal && <GoalEditor goal={property.goal} unit={goalUnit(property.behavior, info)} onCommit={(goal) => edit({ goal }, 'goal')} />}
      <fieldset className="weight-fields">
        <legend>Weight</legend>
        <p className="hint" aria-label="Inferred weight">
          Inferred from its place: <strong>{formatWeight(inferred)}</strong>
        </p>
        <label className="field checkbox-field">
          <input
            type="checkbox"
            checked={property.weightOverride != null}
            onChange={(e) => edit({ weightOverride: e.target.checked ? Number(inferred.toFixed(1)) : null })}
          />
          <span>Override the weight</span>
        </label>
        {property.weightOverride != null && (
          <NumberField
            label="Weight override"
            value={property.weightOverride}
            step={1}
            rule={{ min: 0 }}
            onCommit={(w) => edit({ weightOverride: w }, 'weight')}
          />
        )}
        <label className="field checkbox-field">
          <input type="checkbox" checked={!!property.muted} onChange={(e) => edit({ muted: e.target.checked })} />
          <span>Mute (weight 0)</span>
        </label>
      </fieldset>
      <ItemOrderButtons itemId={property.id} what="property" />
    </section>
  );
}

// The strip under the simulator: tabs for the joint plot, the per-property costs, the event log
// and the robot link, with the trajectory export always at hand.
import { useState } from 'react';
import { CostPlot } from '../../plots/CostPlot';
import { LinkPanel } from '../../link/ui/LinkPanel';
import { JointPlot } from '../../plots/JointPlot';
import { usePlaybackStore } from '../../store/playbackStore';
import { EventLog } from './EventLog';
import { TrajectoryExport } from './TrajectoryExport';
import './playback.css';

const TABS = [
  ['joints', 'Joints'],
  ['costs', 'Costs'],
  ['log', 'Event log'],
  ['link', 'Robot link'],
] as const;
type Tab = (typeof TABS)[number][0];

export function PlaybackPanel() {
  const [tab, setTab] = useState<Tab>('joints');
  const entries = usePlaybackStore((s) => s.log.length);
  return (
    <section className="playback-panel" aria-label="Playback details">
      <div className="panel-head">
        <div role="tablist" aria-label="Playback views">
          {TABS.map(([id, label]) => (
            <button key={id} type="button" role="tab" id={`tab-${id}`} aria-selected={tab === id} aria-controls={`view-${id}`} onClick={() => setTab(id)}>
              {label}
              {id === 'log' && entries ? ` (${entries})` : ''}
            </button>
          ))}
        </div>
        <TrajectoryExport />
      </div>
      <div className="panel-body" role="tabpanel" id={`view-${tab}`} aria-labelledby={`tab-${tab}`}>
        {tab === 'joints' && <JointPlot />}
        {tab === 'costs' && <CostPlot />}
        {tab === 'log' && <EventLog />}
        {tab === 'link' && <LinkPanel />}
      </div>
    </section>
  );
}

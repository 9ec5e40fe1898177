// Live problems of the program; clicking one selects its culprit.
import { useMemo } from 'react';
import { obstacleIssues } from '../program/obstacles';
import { validateProgram, type IssueTarget, type ProgramIssue } from '../program/validate';
import { useObstacleStore } from '../store/obstacleStore';
import { useProgramStore } from '../store/programStore';
import { useRobotStore } from '../store/robotStore';
import { useSelectionStore, type Selection } from '../store/selectionStore';

function selectionFor(target: IssueTarget): Selection {
  if (target.kind === 'state') return { kind: 'state', stateId: target.stateId };
  if (target.kind === 'item') return { kind: 'item', stateId: target.stateId, itemId: target.itemId };
  if (target.kind === 'transition') return { kind: 'transition', transitionId: target.transitionId };
  return null;
}

export function useProgramIssues(): ProgramIssue[] {
  const program = useProgramStore((s) => s.program);
  const info = useRobotStore((s) => s.info);
  const robotName = useRobotStore((s) => s.name);
  const hits = useObstacleStore((s) => s.hits);
  return useMemo(
    () => [...validateProgram(program, info, robotName), ...obstacleIssues(hits, robotName || info?.name || 'the robot')],
    [program, info, robotName, hits],
  );
}

export function ValidationPanel() {
  const issues = useProgramIssues();
  const select = useSelectionStore((s) => s.select);
  const errors = issues.filter((i) => i.severity === 'error').length;
  return (
    <section className="inspector-section validation-panel" aria-label="Problems">
      <h3>
        Problems{' '}
        <span className={`count${errors ? ' bad' : ''}`}>
          {issues.length === 0
            ? 'none'
            : `${errors} error${errors === 1 ? '' : 's'}, ${issues.length - errors} warning${issues.length - errors === 1 ? '' : 's'}`}
        </span>
      </h3>
      <ul>
        {issues.map((issue, i) => (
          <li key={i}>
            <button type="button" className={`issue ${issue.severity}`} title={issue.message} onClick={() => select(selectionFor(issue.target))}>
              <span className="issue-icon" aria-hidden="true">
                {issue.severity === 'error' ? '✖' : '▲'}
              </span>
              <span className="visually-hidden">{issue.severity}: </span>
              <span className="issue-text">{issue.message}</span>
            </button>
          </li>
        ))}
      </ul>
    </section>
  );
}

// Live validation of a program in the editor: every problem points at its culprit so the panel can
// select it. Bad numbers come from the schema (one set of rules); the rest are checks of meaning.
import type { RobotInfo } from '../solver/types';
import { BEHAVIORS } from './behaviors';
import { RESERVED_PREFIX } from './compile';
import { issuesOf, programShellSchema, stateIssues, structureIssues, type StructureIssue } from './schema';
import type { Program, ProgramState, Transition } from './types';

export type IssueTarget =
  | { kind: 'program' }
  | { kind: 'state'; stateId: string }
  | { kind: 'item'; stateId: string; itemId: string }
  | { kind: 'transition'; transitionId: string }
  | { kind: 'shape'; name: string };

export type ProgramIssue = {
  severity: 'error' | 'warning';
  code:
    | 'invalidValue'
    | 'unknownLink'
    | 'unknownJoint'
    | 'unreachable'
    | 'deadEnd'
    | 'emptyState'
    | 'duplicateTransition'
    | 'ambiguousEvent'
    | 'leavesPowerOff'
    | 'selfTransition'
    | 'sameStateName'
    | 'reservedName'
    | 'obstacleIntersects';
  message: string;
  target: IssueTarget;
};

/** Maps a schema path to the thing it is inside (an item, a state, a transition, a shape). */
function targetOf(program: Program, path: readonly PropertyKey[]): IssueTarget {
  const [head, a, b, c, d, e] = path;
  if (head === 'states' && typeof a === 'number' && program.states[a]) {
    const state = program.states[a];
    if (b === 'items' && typeof c === 'number' && state.items[c]) {
      const item = state.items[c];
      const child = item.type === 'group' && d === 'items' && typeof e === 'number' ? item.items[e] : undefined;
      return { kind: 'item', stateId: state.id, itemId: (child ?? item).id };
    }
    return { kind: 'state', stateId: state.id };
  }
  if (head === 'transitions' && typeof a === 'number' && program.transitions[a]) return { kind: 'transition', transitionId: program.transitions[a].id };
  if (head === 'environment' && typeof a === 'number' && program.environment[a]) return { kind: 'shape', name: program.environment[a].name };
  return { kind: 'program' };
}

/**
 * The last check of the program but its states, with the fields it checked (by identity): an edit
 * of a state keeps every other field's object, so a large program's 200 transitions are not parsed
 * again after each edit of a state.
 */
let lastShell: { fields: unknown[]; issues: StructureIssue[] } | null = null;

function shellIssues(program: Program): StructureIssue[] {
  const fields = Object.entries(program).flatMap(([key, value]): unknown[] => [key, key === 'states' ? Array.isArray(value) : value]);
  if (lastShell?.fields.length === fields.length && lastShell.fields.every((f, i) => f === fields[i])) return lastShell.issues;
  const shell = programShellSchema.safeParse(program);
  lastShell = { fields, issues: shell.success ? [] : issuesOf(shell.error) };
  return lastShell.issues;
}

/** The schema's problems, as `programSchema` finds them: the rest of the program, each state, the structure. */
function schemaIssues(program: Program): ProgramIssue[] {
  const states = (Array.isArray(program.states) ? program.states : []).flatMap((s, si) =>
    stateIssues(s).map((i) => ({ ...i, path: ['states', si, ...i.path] })),
  );
  // in the order of the program's fields, as one parse of the whole would list them
  const keys = Object.keys(programShellSchema.shape);
  const typed = [...shellIssues(program), ...states];
  const rank = (i: StructureIssue) => {
    const k = keys.indexOf(String(i.path[0]));
    return k < 0 ? keys.length : k; // an issue of the whole value last
  };
  const found = [...typed.sort((a, b) => rank(a) - rank(b)), ...structureIssues(program)];
  return found.map((i) => ({
    severity: 'error',
    code: 'invalidValue',
    message: `${i.path.filter((k) => typeof k === 'string').slice(-1)[0] ?? 'value'}: ${i.message}`,
    target: targetOf(program, i.path),
  }));
}

/** A state's unknown link and joint names and reserved ids, kept per state object for the robot (by identity) and its name. */
const stateRobotProblems = new WeakMap<ProgramState, { robot: RobotInfo; robotName: string; issues: ProgramIssue[] }>();

function stateRobotIssues(state: ProgramState, robot: RobotInfo, robotName: string, names: () => { links: Set<string>; joints: Set<string> }): ProgramIssue[] {
  const known = stateRobotProblems.get(state);
  if (known && known.robot === robot && known.robotName === robotName) return known.issues;
  const { links, joints } = names();
  const out: ProgramIssue[] = [];
  for (const item of state.items)
    for (const p of item.type === 'property' ? [item] : item.items) {
      const params = p.behavior as unknown as Record<string, unknown>;
      if (p.id.startsWith(RESERVED_PREFIX))
        out.push({
          severity: 'error',
          code: 'reservedName',
          message: `“${p.name}”: ids starting with ${RESERVED_PREFIX} are reserved`,
          target: { kind: 'item', stateId: state.id, itemId: p.id },
        });
      for (const param of BEHAVIORS[p.behavior.kind].params) {
        const value = params[param.key];
        if (param.type === 'link' && !links.has(String(value)))
          out.push({
            severity: 'error',
            code: 'unknownLink',
            message: `“${p.name}” in ${state.name}: ${robotName} has no link “${String(value)}”`,
            target: { kind: 'item', stateId: state.id, itemId: p.id },
          });
        if (param.type === 'joint' && !joints.has(String(value)))
          out.push({
            severity: 'error',
            code: 'unknownJoint',
            message: `“${p.name}” in ${state.name}: ${robotName} has no movable joint “${String(value)}”`,
            target: { kind: 'item', stateId: state.id, itemId: p.id },
          });
      }
    }
  stateRobotProblems.set(state, { robot, robotName, issues: out });
  return out;
}

function robotIssues(program: Program, robot: RobotInfo, robotName: string): ProgramIssue[] {
  let sets: { links: Set<string>; joints: Set<string> } | null = null;
  const names = () => (sets ??= { links: new Set(robot.links), joints: new Set(robot.joints.filter((j) => j.kind !== 'fixed').map((j) => j.name)) });
  const out = program.states.flatMap((state) => stateRobotIssues(state, robot, robotName, names));
  const { links } = names();
  for (const shape of program.environment)
    if (shape.frame !== 'world' && !links.has(shape.frame))
      out.push({
        severity: 'error',
        code: 'unknownLink',
        message: `shape “${shape.name}” is attached to “${shape.frame}”, which ${robotName} lacks`,
        target: { kind: 'shape', name: shape.name },
      });
  return out;
}

/** The transitions leaving each state, in program order. */
function outgoingOf(transitions: Transition[]): Map<string, Transition[]> {
  const out = new Map<string, Transition[]>();
  for (const t of transitions) {
    const list = out.get(t.from);
    if (list) list.push(t);
    else out.set(t.from, [t]);
  }
  return out;
}

function reachable(from: string, outgoing: Map<string, Transition[]>): Set<string> {
  const seen = new Set([from]);
  const queue = [from];
  for (let i = 0; i < queue.length; i++) {
    for (const t of outgoing.get(queue[i]) ?? []) {
      if (seen.has(t.to)) continue;
      seen.add(t.to);
      queue.push(t.to);
    }
  }
  return seen;
}

const triggerText = (t: Transition) => (t.trigger.type === 'event' ? `event “${t.trigger.label}”` : `after ${t.trigger.seconds} s`);

function graphIssues(program: Program): ProgramIssue[] {
  const out: ProgramIssue[] = [];
  const powerOn = program.states.find((s) => s.kind === 'powerOn');
  const leaving = outgoingOf(program.transitions);
  const seen = powerOn ? reachable(powerOn.id, leaving) : new Set<string>();
  const names = new Set<string>();
  for (const s of program.states) {
    const outgoing = leaving.get(s.id) ?? [];
    const target = { kind: 'state', stateId: s.id } as const;
    // (an unreachable Power Off is also the "program never ends" warning)
    if (powerOn && !seen.has(s.id)) out.push({ severity: 'warning', code: 'unreachable', message: `${s.name} cannot be reached from Power On`, target });
    if (s.kind === 'powerOff' && outgoing.length > 0)
      out.push({ severity: 'error', code: 'leavesPowerOff', message: `Power Off is final: remove the transitions leaving it`, target });
    if (s.kind !== 'powerOff' && outgoing.length === 0)
      out.push({ severity: 'warning', code: 'deadEnd', message: `${s.name} has no way out (no outgoing transition)`, target });
    if (s.kind === 'state' && s.items.length === 0) out.push({ severity: 'warning', code: 'emptyState', message: `${s.name} has no properties`, target });
    if (names.has(s.name))
      out.push({
        severity: 'warning',
        code: 'sameStateName',
        message: `two states are named ${s.name}: Problems and the event log cannot tell them apart`,
        target,
      });
    names.add(s.name);
  }
  // the transitions seen so far, by what makes two the same (sameTransition) and by source and event
  const [triggers, events] = [new Set<string>(), new Set<string>()];
  const triggerKey = (t: Transition) => JSON.stringify([t.from, t.to, t.trigger.type, t.trigger.type === 'event' ? t.trigger.label : t.trigger.seconds]);
  for (const t of program.transitions) {
    const [key, eventKey] = [triggerKey(t), t.trigger.type === 'event' ? JSON.stringify([t.from, t.trigger.label]) : null];
    const [duplicate, ambiguous] = [triggers.has(key), eventKey !== null && events.has(eventKey)];
    triggers.add(key);
    if (eventKey !== null) events.add(eventKey);
    // (the editor refuses these, but a file can hold one: the canvas draws no arrow from a state to itself)
    if (t.from === t.to)
      out.push({
        severity: 'error',
        code: 'selfTransition',
        message: `${nameOf(program, t.from)} has a transition back to itself (${triggerText(t)}): remove it or point it at another state`,
        target: { kind: 'transition', transitionId: t.id },
      });
    if (duplicate)
      out.push({
        severity: 'error',
        code: 'duplicateTransition',
        message: `duplicate transition ${nameOf(program, t.from)} → ${nameOf(program, t.to)} (${triggerText(t)})`,
        target: { kind: 'transition', transitionId: t.id },
      });
    else if (ambiguous)
      out.push({
        severity: 'warning',
        code: 'ambiguousEvent',
        message: `${nameOf(program, t.from)} has two transitions on ${triggerText(t)}; the first one wins`,
        target: { kind: 'transition', transitionId: t.id },
      });
  }
  return out;
}

const nameOf = (program: Program, id: string) => program.states.find((s) => s.id === id)?.name ?? id;

/** Same endpoints and the same trigger: the editor refuses these. */
export function sameTransition(a: Pick<Transition, 'from' | 'to' | 'trigger'>, b: Pick<Transition, 'from' | 'to' | 'trigger'>): boolean {
  if (a.from !== b.from || a.to !== b.to || a.trigger.type !== b.trigger.type) return false;
  return a.trigger.type === 'event'
    ? a.trigger.label === (b.trigger as { label: string }).label
    : a.trigger.seconds === (b.trigger as { seconds: number }).seconds;
}

/**
 * Every problem of `program`; link and joint names are checked when the robot is known. Messages
 * call the robot `robotName` (a preset's name, e.g. Pepper), else the URDF's own name.
 */
export function validateProgram(program: Program, robot: RobotInfo | null, robotName?: string): ProgramIssue[] {
  return [...schemaIssues(program), ...(robot ? robotIssues(program, robot, robotName || robot.name) : []), ...graphIssues(program)];
}

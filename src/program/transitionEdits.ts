// Pure edits of transitions. Duplicates (same endpoints and trigger) are refused, and so is a
// second transition between the same two states dragged on the canvas (edit the existing one).
import { newId } from './ids';
import type { EditResult, Refusal } from './stateEdits';
import { findState } from './stateEdits';
import type { Program, Transition, Trigger } from './types';
import { sameTransition } from './validate';

export const DEFAULT_TRIGGER: Trigger = { type: 'timer', seconds: 1 };
export const DEFAULT_BLEND = 0.5;

export function addTransition(
  program: Program,
  from: string,
  to: string,
  trigger: Trigger = DEFAULT_TRIGGER,
  blend = DEFAULT_BLEND,
): { program: Program; id: string } | Refusal {
  const a = findState(program, from);
  const b = findState(program, to);
  if (!a || !b) return { refused: 'Both ends of a transition must be states.' };
  if (from === to) return { refused: `A transition goes to another state; ${a.name} cannot lead to itself.` };
  if (a.kind === 'powerOff') return { refused: 'Power Off is final: no transition leaves it.' };
  if (b.kind === 'powerOn') return { refused: 'Power On is where the program starts: no transition leads into it.' };
  if (program.transitions.some((t) => t.from === from && t.to === to))
    return { refused: `${a.name} → ${b.name} already exists: edit its trigger in the transition panel instead.` };
  const transition: Transition = { id: newId('tr'), from, to, trigger, blend };
  return { program: { ...program, transitions: [...program.transitions, transition] }, id: transition.id };
}

export function updateTransition(program: Program, id: string, patch: Partial<Pick<Transition, 'trigger' | 'blend' | 'to'>>): EditResult {
  const current = program.transitions.find((t) => t.id === id);
  if (!current) return { refused: 'That transition no longer exists.' };
  const next = { ...current, ...patch };
  if (patch.to !== undefined && !findState(program, patch.to)) return { refused: 'That state no longer exists.' };
  if (program.transitions.some((t) => t.id !== id && sameTransition(t, next)))
    return { refused: 'An identical transition already exists (same states, same trigger).' };
  return { ...program, transitions: program.transitions.map((t) => (t.id === id ? next : t)) };
}

export function removeTransition(program: Program, id: string): EditResult {
  return { ...program, transitions: program.transitions.filter((t) => t.id !== id) };
}

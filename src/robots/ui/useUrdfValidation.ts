// Live validation of URDF text by the solver's own parser (in its worker), debounced; errors carry
// the line they are about.
import { useEffect, useState } from 'react';
import type { RobotInfo } from '../../solver/types';
import { inspectUrdf } from '../../worker/urdfInspector';
import { inspectWithLines, RobotLoadError } from '../loadRobot';
import type { TextPosition } from '../textPosition';
import { stripUndeclaredPrefixedAttributes } from '../urdfText';

export type UrdfVerdict =
  { state: 'checking' } | { state: 'valid'; info: RobotInfo; removed: string[] } | { state: 'invalid'; message: string; position: TextPosition | null };

const CHECKING: UrdfVerdict = { state: 'checking' };

export function useUrdfValidation(text: string, delayMs = 250): UrdfVerdict {
  // the verdict with the text it is about: a newer text is 'checking' until its own verdict is in
  const [checked, setChecked] = useState<{ text: string; verdict: UrdfVerdict } | null>(null);
  useEffect(() => {
    let alive = true;
    const timer = setTimeout(async () => {
      const repaired = stripUndeclaredPrefixedAttributes(text);
      let verdict: UrdfVerdict;
      try {
        const info = await inspectWithLines(repaired.text, inspectUrdf);
        verdict = { state: 'valid', info, removed: repaired.removed };
      } catch (e) {
        const err = e instanceof RobotLoadError ? e : new RobotLoadError('invalidUrdf', String(e));
        verdict = { state: 'invalid', message: err.message, position: err.position };
      }
      if (alive) setChecked({ text, verdict });
    }, delayMs);
    return () => {
      alive = false;
      clearTimeout(timer);
    };
  }, [text, delayMs]);
  return checked?.text === text ? checked.verdict : CHECKING;
}

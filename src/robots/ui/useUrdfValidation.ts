// Live validation of URDF text by the solver's own parser (in its worker), debounced; errors carry
// the line they are about.
import { useEffect, useState } from 'react';
import type { RobotInfo } from '../../solver/types';
import { inspectUrdf } from '../../worker/urdfInspector';
import { inspectWithLines, RobotLoadError } from '../loadRobot';
import type { TextPosition } from '../textPosition';
import { stripUndeclaredPrefixedAttributes } from '../urdfText';

export type UrdfVerdict =
  | { state: 'checking' }
  | { state: 'valid'; info: RobotInfo; removed: string[] }
  | { state: 'invalid'; message: string; position: TextPosition | null };

export function useUrdfValidation(text: string, delayMs = 250): UrdfVerdict {
  const [verdict, setVerdict] = useState<UrdfVerdict>({ state: 'checking' });
  useEffect(() => {
    let alive = true;
    setVerdict({ state: 'checking' });
    const timer = setTimeout(async () => {
      const repaired = stripUndeclaredPrefixedAttributes(text);
      try {
        const info = await inspectWithLines(repaired.text, inspectUrdf);
        if (alive) setVerdict({ state: 'valid', info, removed: repaired.removed });
      } catch (e) {
        if (!alive) return;
        const err = e instanceof RobotLoadError ? e : new RobotLoadError('invalidUrdf', String(e));
        setVerdict({ state: 'invalid', message: err.message, position: err.position });
      }
    }, delayMs);
    return () => {
      alive = false;
      clearTimeout(timer);
    };
  }, [text, delayMs]);
  return verdict;
}

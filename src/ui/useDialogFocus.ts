// What every modal dialog does with the keyboard: on open, focus moves inside (the first match of
// `initial`, tried in order); on close it goes back where it was; Tab and Shift+Tab stay inside;
// Escape closes. Returns the dialog element's onKeyDown.
import { useEffect, useEffectEvent, type KeyboardEvent, type RefObject } from 'react';

const FOCUSABLE =
  'button:not(:disabled), input:not(:disabled):not([hidden]), select:not(:disabled), textarea:not(:disabled), a[href], [tabindex]:not([tabindex="-1"])';

export function useDialogFocus(ref: RefObject<HTMLElement | null>, onClose: () => void, initial = ['input, select, button:not(.modal-close)']) {
  // a dialog with nothing to fill in (Help) takes the focus on its first control, at worst itself
  const focusInside = useEffectEvent(() => {
    const target = [...initial, FOCUSABLE].map((selector) => ref.current?.querySelector<HTMLElement>(selector)).find(Boolean) ?? ref.current;
    target?.focus();
  });
  useEffect(() => {
    // once per opening: the dialog mounts when it opens
    const previous = document.activeElement as HTMLElement | null;
    focusInside();
    return () => previous?.focus?.();
  }, []);

  return (e: KeyboardEvent<HTMLElement>) => {
    if (e.key === 'Escape') {
      e.stopPropagation();
      onClose();
      return;
    }
    if (e.key !== 'Tab') return;
    const items = [...e.currentTarget.querySelectorAll<HTMLElement>(FOCUSABLE)].filter((el) => el.offsetParent !== null);
    if (items.length === 0) return;
    const [first, last] = [items[0], items[items.length - 1]];
    if (e.shiftKey && document.activeElement === first) {
      e.preventDefault();
      last.focus();
    } else if (!e.shiftKey && document.activeElement === last) {
      e.preventDefault();
      first.focus();
    }
  };
}

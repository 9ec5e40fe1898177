// The editor's keyboard shortcuts (listed in shortcuts.ts). Ignored while typing in a field,
// except undo/redo which then stay the field's own.
import { useEffect } from 'react';
import { arrangeStates } from '../editor/canvasView';
import { redo, undo } from '../store/documentActions';
import { copySelection, deleteSelection, duplicateSelection, pasteClipboard } from '../store/programActions';
import { useSelectionStore } from '../store/selectionStore';
import { useUiStore } from '../store/uiStore';
import { isTyping } from '../ui/isTyping';
import { saveDocument } from './fileActions';

export function useShortcuts() {
  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const ui = useUiStore.getState();
      const mod = e.ctrlKey || e.metaKey;
      const key = e.key.toLowerCase();
      if (mod && key === 's') return (e.preventDefault(), saveDocument());
      if (ui.dialog !== null || isTyping(e.target)) return;
      if (mod && key === 'z') return (e.preventDefault(), e.shiftKey ? redo() : undo());
      if (mod && key === 'y') return (e.preventDefault(), redo());
      if (mod && key === 'c') return copySelection();
      if (mod && key === 'v') return (e.preventDefault(), pasteClipboard());
      if (mod && key === 'd') return (e.preventDefault(), duplicateSelection());
      if (e.key === 'Delete' || e.key === 'Backspace') return (e.preventDefault(), deleteSelection());
      if (e.key === '?') return ui.openDialog('help');
      if (!mod && !e.altKey && e.shiftKey && key === 'l') return (e.preventDefault(), arrangeStates());
      if (e.key === 'Escape') return useSelectionStore.getState().select(null);
    };
    window.addEventListener('keydown', onKey);
    return () => window.removeEventListener('keydown', onKey);
  }, []);
}

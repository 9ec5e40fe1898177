// The File menu: New, Open…, Save, Save as…, Export, Import…, and the examples.
import { useEffect, useRef, useState, type KeyboardEvent } from 'react';
import { useUiStore, type Dialog } from '../store/uiStore';
import { EXAMPLES, exportProgram, importFile, newDocument, openExample, saveDocument } from './fileActions';

/** Moves the focus to the next (or previous) item of the menu, round at the ends. */
function focusNext(menu: HTMLElement, forward: boolean) {
  const all = Array.from(menu.querySelectorAll<HTMLElement>('[role="menuitem"]'));
  const at = all.indexOf(document.activeElement as HTMLElement);
  all[(at + (forward ? 1 : all.length - 1)) % all.length]?.focus();
}

type MenuItem = { label: string; hint?: string; fn: () => void };

function menuItems(openDialog: (dialog: Dialog) => void, pickImportFile: () => void): MenuItem[] {
  return [
    { label: 'New', fn: newDocument },
    { label: 'Open…', fn: () => openDialog('open') },
    { label: 'Save', hint: 'Ctrl+S', fn: saveDocument },
    { label: 'Save as…', fn: () => openDialog('saveAs') },
    { label: 'Export .brio.json', fn: exportProgram },
    { label: 'Import…', hint: 'or drop a file', fn: pickImportFile },
    ...EXAMPLES.map((x) => ({ label: `Example: ${x.title}`, fn: () => void openExample(x.file) })),
  ];
}

export function FileMenu() {
  const [open, setOpen] = useState(false);
  const menu = useRef<HTMLDivElement>(null);
  const button = useRef<HTMLButtonElement>(null);
  // kept in state, not a ref: the Import item's action reads it, and render builds the items
  const [fileInput, setFileInput] = useState<HTMLInputElement | null>(null);
  const openDialog = useUiStore((s) => s.openDialog);

  useEffect(() => {
    if (!open) return;
    menu.current?.querySelector<HTMLElement>('[role="menuitem"]')?.focus();
    const close = (e: MouseEvent) => !menu.current?.parentElement?.contains(e.target as Node) && setOpen(false);
    window.addEventListener('mousedown', close);
    return () => window.removeEventListener('mousedown', close);
  }, [open]);

  const items = menuItems(openDialog, () => fileInput?.click());
  const choose = (fn: () => void) => {
    setOpen(false);
    fn();
  };
  const onMenuKeyDown = (e: KeyboardEvent<HTMLDivElement>) => {
    if (e.key === 'Escape') {
      e.stopPropagation();
      setOpen(false);
      button.current?.focus();
    } else if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      focusNext(e.currentTarget, e.key === 'ArrowDown');
    }
  };

  return (
    <div className="menu-wrap">
      <button ref={button} type="button" aria-haspopup="menu" aria-expanded={open} onClick={() => setOpen((o) => !o)}>
        File ▾
      </button>
      {open && (
        <div ref={menu} className="menu" role="menu" aria-label="File" onKeyDown={onMenuKeyDown}>
          {items.map((item) => (
            <button key={item.label} type="button" role="menuitem" onClick={() => choose(item.fn)}>
              {item.label}
              {item.hint && <span className="menu-hint">{item.hint}</span>}
            </button>
          ))}
        </div>
      )}
      <input
        ref={setFileInput}
        type="file"
        accept=".json,.brio.json,application/json"
        hidden
        aria-label="Import a program file"
        onChange={(e) => {
          const file = e.target.files?.[0];
          e.target.value = '';
          if (file) void importFile(file);
        }}
      />
    </div>
  );
}

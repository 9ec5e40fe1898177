// Transient UI state: the one notice shown to the user, and which dialog is open.
import { create } from 'zustand';
import type { FileIssue } from '../program/issues';

export type Notice = { id: number; text: string; tone: 'info' | 'error' };
export type Dialog = null | 'open' | 'saveAs' | 'help' | 'settings' | { kind: 'importErrors'; fileName: string; issues: FileIssue[] };

type UiStore = {
  notice: Notice | null;
  dialog: Dialog;
  notify: (text: string, tone?: Notice['tone']) => void;
  dismissNotice: () => void;
  openDialog: (dialog: Dialog) => void;
  closeDialog: () => void;
};

let counter = 0;

export const useUiStore = create<UiStore>()((set) => ({
  notice: null,
  dialog: null,
  notify: (text, tone = 'info') => set({ notice: { id: ++counter, text, tone } }),
  dismissNotice: () => set({ notice: null }),
  openDialog: (dialog) => set({ dialog }),
  closeDialog: () => set({ dialog: null }),
}));

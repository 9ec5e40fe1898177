// Keyboard shortcuts, listed once for the help overlay. useShortcuts (editing), the state canvas (Enter, F2 on a state) and the playback controls (Space, 1–9) handle them.
export const SHORTCUTS = [
  { keys: 'Ctrl/⌘ + Z', does: 'Undo' },
  { keys: 'Ctrl/⌘ + Shift + Z  or  Ctrl + Y', does: 'Redo' },
  { keys: 'Ctrl/⌘ + C / V', does: 'Copy / paste the selected state' },
  { keys: 'Ctrl/⌘ + D', does: 'Duplicate the selected state' },
  { keys: 'Delete / Backspace', does: 'Delete the selected state, property or transition' },
  { keys: 'Alt + ↑ / ↓', does: 'Move the focused property up or down' },
  { keys: 'Shift + L', does: 'Arrange the states automatically (one undo step)' },
  { keys: 'Enter / F2', does: 'On a focused state (Tab to it): select it / rename it' },
  { keys: 'Ctrl/⌘ + S', does: 'Save (Save as the first time)' },
  { keys: 'Space', does: 'Play / pause (from the page or the 3D view)' },
  { keys: '1 – 9', does: "While playing: fire the active state's n-th event transition" },
  { keys: '?', does: 'This help' },
  { keys: 'Escape', does: 'Close a dialog, clear the selection' },
];

// Whether the canvas's rows carry their text. Zoomed out past legible text (StateCanvas's
// LEGIBLE_ZOOM) a property row is only its colour bar: its name, target and weight stay in its
// accessible name and tooltip, and its text spans are not made. In a 200-state program that is some
// 14 000 DOM nodes and their fibres fewer to lay out, style and garbage-collect on every edit.
import { createContext } from 'react';

export const RowTextContext = createContext(true);

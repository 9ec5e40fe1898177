// A <select> of every state lists its options once it is reached (focus, pointer): selecting a state
// of a 200-state program made 200 options per chooser, and their style and layout, for lists seldom
// opened. Until then a chooser holds the option it shows.
import { useState } from 'react';

/** Whether the chooser lists its options yet, and the handlers that make it: spread them on the <select>. */
export function useListOnReach(): { listed: boolean; reach: { onFocus: () => void; onPointerDown: () => void } } {
  const [listed, setListed] = useState(false);
  const list = () => setListed(true);
  return { listed, reach: { onFocus: list, onPointerDown: list } };
}

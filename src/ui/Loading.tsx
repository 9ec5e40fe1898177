// What a part of the studio shows while its code loads (the 3D view, the canvas, a dialog): a
// visible, announced placeholder, never a blank area.
export function Loading({ what, overlay = false }: { what: string; overlay?: boolean }) {
  return (
    <div className={overlay ? 'loading-part loading-overlay' : 'loading-part'} role="status" aria-live="polite">
      Loading {what}…
    </div>
  );
}

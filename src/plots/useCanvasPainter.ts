// Repaints a canvas from the live store a few times a second (not every frame: a plot needs
// no more), sized to its element and the device pixel ratio.
import { useEffect, useEffectEvent, useRef } from 'react';

const PAINT_MS = 100;

export function useCanvasPainter(paint: (ctx: CanvasRenderingContext2D, width: number, height: number) => void) {
  const ref = useRef<HTMLCanvasElement>(null);
  const painter = useEffectEvent(paint); // the newest `paint`, without restarting the interval
  useEffect(() => {
    const paintNow = () => {
      const canvas = ref.current;
      if (!canvas) return;
      const dpr = window.devicePixelRatio || 1;
      const w = Math.max(1, Math.round(canvas.clientWidth * dpr));
      const h = Math.max(1, Math.round(canvas.clientHeight * dpr));
      if (canvas.width !== w || canvas.height !== h) {
        canvas.width = w;
        canvas.height = h;
      }
      const ctx = canvas.getContext('2d');
      if (!ctx) return;
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      ctx.clearRect(0, 0, w, h);
      painter(ctx, w / dpr, h / dpr);
    };
    paintNow(); // at once: a plot shown (its tab chosen) is not blank for its first interval
    const id = setInterval(paintNow, PAINT_MS);
    return () => clearInterval(id);
  }, []);
  return ref;
}

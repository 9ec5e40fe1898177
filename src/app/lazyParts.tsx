// The studio's heavy parts, each in its own chunk, loaded when first shown: the 3D view (three.js,
// react-three-fiber, the robot loaders), the state canvas (React Flow) and the dialogs.
import { lazy, Suspense, type ComponentType } from 'react';
import { Loading } from '../ui/Loading';

function part<P extends object>(load: () => Promise<ComponentType<P>>, what: string, overlay = false) {
  const Lazy = lazy(async () => ({ default: await load() }));
  return function LazyPart(props: P) {
    return (
      <Suspense fallback={<Loading what={what} overlay={overlay} />}>
        <Lazy {...props} />
      </Suspense>
    );
  };
}

export const LazySimulator = part(() => import('../sim/Simulator').then((m) => m.Simulator), 'the 3D view');
export const LazyStateCanvas = part(() => import('./StateCanvasPane').then((m) => m.StateCanvasPane), 'the state canvas');
export const LazyDialogs = part(() => import('./Dialogs').then((m) => m.Dialogs), 'the dialog', true);

import type { Point } from '../../math';
import type { Phase } from '../../scene/marks/handle';
import type { KeysOfKind, ParamSpec } from './schema';
import type { SlideContext } from '../types';

/**
 * What a points param was before the last change, for a faint "before" curve (local vs global
 * control): a drag compares with the state at its start however many moves it makes; a key press,
 * Reset or Undo compares with the state just before it. Transient feedback, not a param. Create it
 * before the slide's own `ctx.onParams(update)`, so `before` is current when update runs, and give
 * `phase` to the handles (`pointHandles(..., { onPhase: tracker.phase })`).
 */
export function beforeChange<S extends ParamSpec>(
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'points'>,
): { readonly before: readonly Point[]; phase(phase: Phase): void } {
  const read = (): readonly Point[] => ctx.params[key] as readonly Point[];
  let shown = read();
  let before = shown;
  let dragging = false;
  ctx.onParams(() => {
    const now = read();
    if (!dragging && now !== shown) before = shown;
    shown = now;
  });
  return {
    get before() {
      return before;
    },
    phase(phase) {
      if (phase === 'start') [before, dragging] = [shown, true];
      else if (phase === 'end') dragging = false;
    },
  };
}

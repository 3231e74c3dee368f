import { equalUCount, equalUTicksInto, type Curve } from '../../math';
import { CrossMarks } from '../../scene/marks/cross-marks';
import type { Panel } from '../../scene/panel/panel';
import { surface } from '../../scene/theme';
import { toggle } from './controls';
import type { KeysOfKind, ParamSpec } from './schema';
import type { SlideContext } from '../types';
import kitText from './text';

/** Ticks per segment: u = 0, 1/10, 2/10, … on one segment. */
export const EQUAL_U_PER_SEGMENT = 10;

export interface EqualUOptions {
  /** Where the toggle goes (the side column); omit to bind no toggle (another panel's toggle drives it). */
  parent?: HTMLElement;
  /** Ticks per segment (default EQUAL_U_PER_SEGMENT). */
  perSegment?: number;
  /** Most segments a curve of this slide will have (for the buffer). */
  maxSegments?: number;
  color?: string;
  label?: string;
  /** Shown also when this says so (a revealed answer draws the ticks whatever the toggle says). */
  also?: () => boolean;
}

/**
 * Equal-u tick marks on a parametric curve, shown while the bool param `key` is on: a mark across
 * the curve at each u = k/n (src/math/arc-length/equal-u.ts), so that parametric speed is visible as spacing.
 * Call `set(curve)` from the slide's update; the toggle (if `parent`) binds to the param.
 */
export function equalUTicks<S extends ParamSpec>(
  panel: Panel,
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'bool'>,
  o: EqualUOptions = {},
): { marks: CrossMarks; set(curve: Curve | null): void; refresh(): void } {
  const per = o.perSegment ?? EQUAL_U_PER_SEGMENT;
  const cap = per * (o.maxSegments ?? 8) + 1;
  const marks = new CrossMarks({ capacity: cap, length: 22, width: 4, color: o.color ?? surface().text });
  const buf = new Float32Array(Math.max(cap, 8 * per + 1) * 6);
  panel.add(marks);
  if (o.parent) toggle(o.parent, ctx, key, o.label ?? kitText.equalU);
  let curve: Curve | null = null;
  const draw = (): void => {
    const on = (ctx.params[key] as boolean) || (o.also?.() ?? false);
    marks.visible = on && curve !== null;
    if (marks.visible && curve) {
      // more segments than the buffer was made for: fewer ticks per segment, never none
      const p = equalUCount(curve, per) <= cap ? per : Math.max(1, Math.floor((cap - 1) / curve.segments));
      marks.setMarks(buf, equalUTicksInto(curve, p, buf));
    }
    panel.invalidate();
  };
  ctx.onParams(draw);
  return {
    marks,
    refresh: draw,
    set(c) {
      curve = c;
      draw();
    },
  };
}

import { Arrow } from '../../scene/marks/arrow';
import { Handle } from '../../scene/marks/handle';
import type { Bounds2, Panel } from '../../scene/panel/panel';
import { color } from '../../scene/theme';
import type { KeysOfKind, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';

/**
 * The deck's one tangent-arrow convention: every tangent arrow is drawn at a third of P′ (P′ per
 * segment, d/du over one segment). For a Hermite segment that is exactly the Bézier control offset
 * (P′(0)/3 = p2 − p1), and tangents long enough for a visible curve still fit in the panel. Every
 * slide that draws a tangent arrow uses this constant and shows TANGENT_NOTE.
 */
export const TANGENT_SCALE = 1 / 3;
/** Barb length of a tangent arrow, CSS px. */
const HEAD_PX = 14;

export interface TangentRigOptions<S extends ParamSpec> {
  /** The points param (p1, p2, ...) and the tangents param (P′ at each point), same length. */
  points: KeysOfKind<S, 'points'>;
  tangents: KeysOfKind<S, 'points'>;
  /** Labels of the points ('p1') and of their tangents ('P′(0)'), one each per point. */
  pointLabels: readonly string[];
  tangentLabels: readonly string[];
  /** Default: the key colour for points, the accent colour for tangents (as on every Hermite slide). */
  pointColor?: string;
  tangentColor?: string;
  /** The panel's world rectangle: every handle (tangent tips included) stays inside it. */
  bounds: Bounds2;
}

/**
 * Hermite geometry bound by key: draggable points, and a draggable handle at the tip of each
 * point's tangent arrow. Moving a point carries its tangent along; moving a tip changes only the
 * tangent. Arrows and handles follow the params; the handles are disposed with the panel.
 */
export function tangentRig<S extends ParamSpec>(
  panel: Panel,
  ctx: SlideContext<S>,
  o: TangentRigOptions<S>,
): Arrow[] {
  const P = (): readonly (readonly number[])[] => ctx.params[o.points] as number[][];
  const T = (): readonly (readonly number[])[] => ctx.params[o.tangents] as number[][];
  const write = (
    key: string,
    list: readonly (readonly number[])[],
    i: number,
    q: number[],
    commit: boolean,
  ): void =>
    ctx.set({ [key]: list.map((x, j) => (j === i ? q : x)) } as unknown as Partial<ParamValues<S>>, {
      commit,
    });
  const n = o.pointLabels.length;
  const pointColor = o.pointColor ?? color('key');
  const tangentColor = o.tangentColor ?? color('accent');
  const arrows = Array.from({ length: n }, () => new Arrow({ width: 4, color: tangentColor }));
  panel.add(...arrows);
  const bounds = { min: [o.bounds.x[0], o.bounds.y[0]], max: [o.bounds.x[1], o.bounds.y[1]] };
  // Tips first, points after: where a tip sits on its point, the point is on top and grabbed.
  const tips = Array.from(
    { length: n },
    (_, i) =>
      new Handle(panel, {
        label: o.tangentLabels[i]!,
        get: () => tipOf(P()[i]!, T()[i]!),
        color: tangentColor,
        ...bounds,
        describe: (q) => {
          const t = tangentOf(P()[i]!, q);
          return `${o.tangentLabels[i]!} = (${t.map((v) => v.toFixed(2)).join(', ')})`;
        },
        onMove: (q, phase) => {
          if (phase !== 'start') write(o.tangents, T(), i, tangentOf(P()[i]!, q), phase === 'end');
        },
      }),
  );
  const points = Array.from(
    { length: n },
    (_, i) =>
      new Handle(panel, {
        label: o.pointLabels[i]!,
        get: () => P()[i]!,
        color: pointColor,
        ...bounds,
        onMove: (q, phase) => {
          if (phase !== 'start') write(o.points, P(), i, q, phase === 'end');
        },
      }),
  );
  const handles = [...tips, ...points];
  const follow = (): void => {
    const head = HEAD_PX / Math.max(1, panel.pixelsPerUnit());
    P().forEach((q, i) => arrows[i]?.set(q, tipOf(q, T()[i]!), head));
    for (const h of handles) h.refresh();
    panel.invalidate();
  };
  ctx.onParams(follow);
  panel.onLayout(follow);
  follow();
  return arrows;
}

export function tipOf(p: readonly number[], t: readonly number[]): number[] {
  return p.map((v, d) => v + TANGENT_SCALE * (t[d] ?? 0));
}

export function tangentOf(p: readonly number[], tip: readonly number[]): number[] {
  return p.map((v, d) => ((tip[d] ?? v) - v) / TANGENT_SCALE);
}

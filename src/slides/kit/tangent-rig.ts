import { Arrow } from '../../scene/arrow';
import { Handle, type Phase } from '../../scene/handle';
import type { Panel } from '../../scene/panel';

/**
 * Tangent arrows are drawn at a third of their length (as on the Bézier slide: P′(0)/3 = p2 − p1),
 * so tangents long enough for a visible curve still fit in the panel.
 */
export const TANGENT_SCALE = 1 / 3;

export interface TangentRigOptions {
  /** Labels of the points ('p1') and of their tangents ('P′(0)'), one each per point. */
  pointLabels: readonly string[];
  tangentLabels: readonly string[];
  pointColor: string;
  tangentColor: string;
  /** World bounds for every handle (tangent tips included). */
  min: readonly number[];
  max: readonly number[];
  /** Current state (read at the start of every move, so other handles' moves are seen). */
  get(): { p: readonly (readonly number[])[]; t: readonly (readonly number[])[] };
  set(p: number[][], t: number[][], phase: Phase): void;
}

/**
 * Draggable points with a draggable tangent handle at the tip of each one's arrow (Hermite
 * geometry): moving a point carries its tangent along; moving a tip changes only the tangent.
 */
export class TangentRig {
  private readonly points: Handle[];
  private readonly tips: Handle[];
  readonly arrows: Arrow[];

  constructor(
    private readonly panel: Panel,
    o: TangentRigOptions,
  ) {
    const n = o.pointLabels.length;
    const init = o.get();
    this.arrows = Array.from({ length: n }, () => new Arrow({ width: 4, color: o.tangentColor }));
    panel.add(...this.arrows);
    const copy = (a: readonly (readonly number[])[]): number[][] => a.map((q) => [...q]);
    this.tips = Array.from(
      { length: n },
      (_, i) =>
        new Handle(panel, {
          label: o.tangentLabels[i]!,
          position: tipOf(init.p[i]!, init.t[i]!),
          color: o.tangentColor,
          min: o.min,
          max: o.max,
          describe: (q) => {
            const t = tangentOf(o.get().p[i]!, q);
            return `${o.tangentLabels[i]!} = (${t.map((v) => v.toFixed(2)).join(', ')})`;
          },
          onMove: (q, phase) => {
            const s = o.get();
            const t = copy(s.t);
            t[i] = tangentOf(s.p[i]!, q);
            o.set(copy(s.p), t, phase);
          },
        }),
    );
    this.points = Array.from(
      { length: n },
      (_, i) =>
        new Handle(panel, {
          label: o.pointLabels[i]!,
          position: init.p[i]!,
          color: o.pointColor,
          min: o.min,
          max: o.max,
          onMove: (q, phase) => {
            const s = o.get();
            const p = copy(s.p);
            p[i] = q;
            o.set(p, copy(s.t), phase);
          },
        }),
    );
  }

  /** Follow the state: handles and arrows. */
  update(p: readonly (readonly number[])[], t: readonly (readonly number[])[]): void {
    const head = 14 / Math.max(1, this.panel.pixelsPerUnit());
    p.forEach((q, i) => {
      const tip = tipOf(q, t[i]!);
      this.points[i]?.set(q);
      this.tips[i]?.set(tip);
      this.arrows[i]?.set(q, tip, head);
    });
    this.panel.invalidate();
  }

  dispose(): void {
    for (const h of [...this.points, ...this.tips]) h.dispose();
  }
}

export function tipOf(p: readonly number[], t: readonly number[]): number[] {
  return p.map((v, d) => v + TANGENT_SCALE * (t[d] ?? 0));
}

export function tangentOf(p: readonly number[], tip: readonly number[]): number[] {
  return p.map((v, d) => ((tip[d] ?? v) - v) / TANGENT_SCALE);
}

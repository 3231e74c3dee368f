import { worldToBoxInto } from '../../scene/panel/mapping';
import type { Panel } from '../../scene/panel/panel';
import './panel-guide.css';

/** A stop of the guide: a world point on one of the panels, and the name written beside it ('' none). */
export interface GuideStop {
  panel: Panel;
  x: number;
  y: number;
  label: string;
}

const SVG = 'http://www.w3.org/2000/svg';

/**
 * One connected guide drawn across several panels of a row (speed-pipeline: t* → s* → u* → P): a
 * straight line between two stops on the same panel, a curved arrow from one panel to the next, and
 * a label at each named stop. It lies over the panels as one SVG that takes no pointer events, so the
 * cursors and the object under it stay draggable. The panels' boxes are measured when their layout
 * changes (and on the first draw), never on the ticks: a tick only maps world → box → the row.
 */
export class PanelGuide {
  private readonly svg: SVGSVGElement;
  private readonly paths: SVGPathElement[] = [];
  private readonly labels: SVGTextElement[] = [];
  /** Each panel's view box relative to the row, in the row's own (unscaled) pixels. */
  private readonly boxes = new Map<Panel, { left: number; top: number; width: number; height: number }>();
  private stale = true;
  private readonly fxy = new Float64Array(2);
  private readonly off: (() => void)[] = [];

  constructor(
    private readonly row: HTMLElement,
    panels: readonly Panel[],
    color: string,
    /** How many stops the guide has at most. */
    capacity: number,
  ) {
    if (getComputedStyle(row).position === 'static') row.style.position = 'relative';
    const svg = (this.svg = document.createElementNS(SVG, 'svg'));
    svg.classList.add('panel-guide');
    svg.setAttribute('aria-hidden', 'true'); // the panels' descriptions carry the words
    svg.style.setProperty('--guide-color', color);
    const id = `guide-head-${Math.random().toString(36).slice(2, 8)}`;
    const defs = document.createElementNS(SVG, 'defs');
    const marker = document.createElementNS(SVG, 'marker');
    marker.id = id;
    for (const [k, v] of Object.entries({
      viewBox: '0 0 10 10',
      refX: '9',
      refY: '5',
      markerWidth: '5',
      markerHeight: '5',
      orient: 'auto-start-reverse',
    }))
      marker.setAttribute(k, v);
    const head = document.createElementNS(SVG, 'path');
    head.setAttribute('d', 'M0 0 L10 5 L0 10 z');
    head.classList.add('panel-guide-head');
    marker.append(head);
    defs.append(marker);
    svg.append(defs);
    for (let i = 0; i < capacity; i++) {
      const p = document.createElementNS(SVG, 'path');
      p.classList.add('panel-guide-line');
      const t = document.createElementNS(SVG, 'text');
      t.classList.add('panel-guide-label');
      svg.append(p, t);
      this.paths.push(p);
      this.labels.push(t);
      this.paths[i]!.dataset.head = id;
    }
    row.append(svg);
    for (const p of panels) this.off.push(p.onLayout(() => (this.stale = true)));
  }

  private measure(): void {
    this.stale = false;
    const r = this.row.getBoundingClientRect();
    // Under reveal's scale the client rectangles are scaled; the SVG is drawn in the row's own pixels.
    const k = r.width > 0 ? this.row.offsetWidth / r.width : 1;
    this.svg.setAttribute('viewBox', `0 0 ${this.row.offsetWidth} ${this.row.offsetHeight}`);
    for (const panel of this.boxes.keys()) {
      const b = panel.view.getBoundingClientRect();
      this.boxes.set(panel, {
        left: (b.left - r.left) * k,
        top: (b.top - r.top) * k,
        width: b.width * k,
        height: b.height * k,
      });
    }
  }

  /** A stop in the row's pixels, written into this.fxy. */
  private place(s: GuideStop): void {
    if (!this.boxes.has(s.panel)) {
      this.boxes.set(s.panel, { left: 0, top: 0, width: 0, height: 0 });
      this.stale = true;
    }
    if (this.stale) this.measure();
    const b = this.boxes.get(s.panel)!;
    worldToBoxInto(s.panel.shown, s.x, s.y, this.fxy);
    this.fxy[0] = b.left + this.fxy[0]! * b.width;
    this.fxy[1] = b.top + this.fxy[1]! * b.height;
  }

  /** Draw the guide through `stops` in order (at most `capacity`); non-finite stops end it there. */
  set(stops: readonly GuideStop[]): void {
    let px = NaN;
    let py = NaN;
    let prev: Panel | null = null;
    for (let i = 0; i < this.paths.length; i++) {
      const s = stops[i];
      const path = this.paths[i]!;
      const label = this.labels[i]!;
      if (!s || !Number.isFinite(s.x) || !Number.isFinite(s.y)) {
        path.removeAttribute('d');
        label.textContent = '';
        prev = null;
        continue;
      }
      this.place(s);
      const x = this.fxy[0]!;
      const y = this.fxy[1]!;
      if (prev === null) path.removeAttribute('d');
      else if (prev === s.panel) {
        path.setAttribute('d', `M${px.toFixed(1)} ${py.toFixed(1)} L${x.toFixed(1)} ${y.toFixed(1)}`);
        path.removeAttribute('marker-end');
      } else {
        // Across panels: out level from the last stop, then down (or up) onto this one, as one curve.
        path.setAttribute(
          'd',
          `M${px.toFixed(1)} ${py.toFixed(1)} Q${x.toFixed(1)} ${py.toFixed(1)} ${x.toFixed(1)} ${y.toFixed(1)}`,
        );
        path.setAttribute('marker-end', `url(#${path.dataset.head})`);
      }
      if (label.textContent !== s.label) label.textContent = s.label;
      label.setAttribute('x', (x + 10).toFixed(1));
      label.setAttribute('y', (y - 10).toFixed(1));
      px = x;
      py = y;
      prev = s.panel;
    }
  }

  dispose(): void {
    for (const f of this.off.splice(0)) f();
    this.svg.remove();
  }
}

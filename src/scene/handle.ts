import type { Panel } from './panel';
import { addWork } from './stats';
import './handle.css';

export type Phase = 'start' | 'move' | 'end';

export interface HandleOptions {
  /** Name as the slide says it: 'p1', 'P′(0)'. Becomes the aria-label and the visible tag. */
  label: string;
  position: readonly number[];
  color?: string;
  /** Per-axis bounds in world units; the handle is clamped into them. */
  min?: readonly number[];
  max?: readonly number[];
  /** Lock movement to one axis. */
  axis?: 0 | 1 | 2;
  /** Arrow-key step in world units (Shift = ×10). */
  step?: number;
  /** Show the label beside the dot. */
  tag?: boolean;
  /** A further constraint, applied after bounds (e.g. keep a Bézier partner collinear). */
  constrain?: (p: number[]) => number[];
  /** Receives every move; `end` marks the change for undo and the permalink. */
  onMove: (p: number[], phase: Phase) => void;
  /** Text for aria-valuetext; default "p1 at (0.20, 0.50)". */
  describe?: (p: readonly number[]) => string;
  /** Allow Delete/Backspace on the focused handle. */
  onDelete?: () => void;
}

/**
 * A draggable control point: an HTML element over the panel (so it is focusable, named, and has
 * a 44 px touch target) that follows its world position. Pointer capture keeps a fast drag on
 * the handle; arrow keys move it, and the event stops there so the deck does not turn the slide.
 */
export class Handle {
  readonly el: HTMLElement;
  private pos: number[];
  private readonly tagEl: HTMLElement | null;
  private readonly offLayout: () => void;
  private dragging = false;

  constructor(
    private readonly panel: Panel,
    private readonly opts: HandleOptions,
  ) {
    this.pos = [...opts.position];
    const el = document.createElement('div');
    el.className = 'handle';
    el.tabIndex = 0;
    el.setAttribute('role', 'slider');
    el.setAttribute('aria-label', opts.label);
    el.setAttribute('aria-roledescription', 'draggable point');
    el.setAttribute('data-prevent-swipe', '');
    if (opts.color) el.style.setProperty('--handle-color', opts.color);
    this.el = el;
    if (opts.tag !== false) {
      this.tagEl = document.createElement('span');
      this.tagEl.className = 'handle-tag';
      this.tagEl.textContent = opts.label;
      this.tagEl.setAttribute('aria-hidden', 'true');
      el.append(this.tagEl);
    } else this.tagEl = null;
    panel.overlay.append(el);
    el.addEventListener('pointerdown', this.down);
    el.addEventListener('keydown', this.key);
    this.offLayout = panel.onLayout(() => this.place());
    this.place();
  }

  get position(): readonly number[] {
    return this.pos;
  }

  /** Move the handle without reporting (the slide's state changed from elsewhere). */
  set(p: readonly number[]): void {
    // Slides set every handle on every change; only the ones that moved touch the DOM.
    if (p.length === this.pos.length && p.every((v, i) => v === this.pos[i])) return;
    this.pos = [...p];
    this.place();
  }

  setLabel(label: string): void {
    this.el.setAttribute('aria-label', label);
    if (this.tagEl) this.tagEl.textContent = label;
  }

  setVisible(v: boolean): void {
    this.el.hidden = !v;
  }

  private place(): void {
    const [fx, fy] = this.panel.toBox(this.pos);
    this.el.style.left = `${(fx * 100).toFixed(3)}%`;
    this.el.style.top = `${(fy * 100).toFixed(3)}%`;
    const text = this.opts.describe
      ? this.opts.describe(this.pos)
      : `${this.opts.label} at (${this.pos.map((v) => v.toFixed(2)).join(', ')})`;
    this.el.setAttribute('aria-valuetext', text);
    this.el.setAttribute('aria-valuenow', (this.pos[0] ?? 0).toFixed(3));
  }

  private apply(p: number[], phase: Phase): void {
    const q = p.map((v, i) => {
      if (this.opts.axis !== undefined && i !== this.opts.axis) return this.pos[i] ?? v;
      const lo = this.opts.min?.[i] ?? -Infinity;
      const hi = this.opts.max?.[i] ?? Infinity;
      return Number.isFinite(v) ? Math.min(hi, Math.max(lo, v)) : (this.pos[i] ?? 0);
    });
    const r = this.opts.constrain ? this.opts.constrain(q) : q;
    this.pos = r;
    this.place();
    this.opts.onMove([...r], phase);
  }

  private readonly down = (e: PointerEvent): void => {
    if (e.button !== 0 && e.pointerType === 'mouse') return;
    e.preventDefault();
    e.stopPropagation();
    this.el.focus({ preventScroll: true });
    this.el.setPointerCapture(e.pointerId);
    this.dragging = true;
    this.el.classList.add('dragging');
    // Keep the grab offset so the point does not jump under the finger.
    const start = this.panel.fromClient(e.clientX, e.clientY, this.pos);
    const offset = start.map((v, i) => (this.pos[i] ?? 0) - v);
    this.opts.onMove([...this.pos], 'start');
    // Moves are applied once a frame, at its start (Panel.defer): several pointer events in one
    // frame cost one update, and the slide writes the DOM after the frame has read its layout.
    let next: number[] | null = null;
    const flush = (): void => {
      if (!next || !this.dragging) return;
      const p = next;
      next = null;
      this.apply(p, 'move');
    };
    const move = (ev: PointerEvent): void => {
      if (!this.dragging) return;
      const t0 = performance.now();
      ev.preventDefault();
      const w = this.panel.fromClient(ev.clientX, ev.clientY, this.pos);
      next = w.map((v, i) => v + (offset[i] ?? 0));
      this.panel.defer(this, flush);
      addWork(performance.now() - t0);
    };
    const up = (ev: PointerEvent): void => {
      flush();
      this.dragging = false;
      this.el.classList.remove('dragging');
      this.el.removeEventListener('pointermove', move);
      this.el.removeEventListener('pointerup', up);
      this.el.removeEventListener('pointercancel', up);
      if (this.el.hasPointerCapture(ev.pointerId)) this.el.releasePointerCapture(ev.pointerId);
      this.opts.onMove([...this.pos], 'end');
    };
    this.el.addEventListener('pointermove', move);
    this.el.addEventListener('pointerup', up);
    this.el.addEventListener('pointercancel', up);
  };

  private readonly key = (e: KeyboardEvent): void => {
    const step = (this.opts.step ?? 0.02) * (e.shiftKey ? 10 : 1);
    const d: Record<string, [number, number]> = {
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const delta = d[e.key];
    if (delta) {
      e.preventDefault();
      e.stopPropagation();
      const p = [...this.pos];
      p[0] = (p[0] ?? 0) + delta[0];
      p[1] = (p[1] ?? 0) + delta[1];
      this.apply(p, 'end');
    } else if ((e.key === 'Delete' || e.key === 'Backspace') && this.opts.onDelete) {
      e.preventDefault();
      e.stopPropagation();
      this.opts.onDelete();
    }
  };

  dispose(): void {
    this.offLayout();
    this.el.removeEventListener('pointerdown', this.down);
    this.el.removeEventListener('keydown', this.key);
    this.el.remove();
  }
}

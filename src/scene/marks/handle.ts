import type { Panel } from '../panel/panel';
import { addWork } from '../render/stats';
import { pointerDrag } from './pointer-drag';
import './handle.css';
import sceneText from '../text';

export type Phase = 'start' | 'move' | 'end';

export interface HandleOptions {
  /** Name as the slide says it: 'p1', 'P′(0)'. Becomes the aria-label and the visible tag. */
  label: string;
  /** Where the point is now, read from the slide's state: the handle keeps no copy of its own. */
  get: () => readonly number[];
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
 * a 44 px touch target) placed at `get()`. A move goes to `onMove` (the slide's state), and the
 * handle follows when it is told the state changed (`refresh`). Pointer capture keeps a fast drag
 * on the handle; arrow keys move it, and the event stops there so the deck does not turn the slide.
 * A pointer drag gives the focus back when it ends, so the presenter's → turns the slide again.
 */
export class Handle {
  readonly el: HTMLElement;
  private readonly tagEl: HTMLElement | null;
  private readonly offLayout: () => void;
  private readonly disown: () => void;
  private dragging = false;
  /** The position last placed, by identity: a state change that left this point alone costs nothing. */
  private placedFrom: readonly number[] | null = null;
  private written = { left: '', top: '', text: '' };

  constructor(
    private readonly panel: Panel,
    private readonly opts: HandleOptions,
  ) {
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
    this.disown = panel.own(this);
    this.place();
  }

  get position(): readonly number[] {
    return this.opts.get();
  }

  /** The state changed: follow it (only a point that moved touches the DOM). */
  refresh(): void {
    if (this.opts.get() !== this.placedFrom) this.place();
  }

  setLabel(label: string): void {
    if (this.el.getAttribute('aria-label') === label) return;
    this.el.setAttribute('aria-label', label);
    if (this.tagEl) this.tagEl.textContent = label;
  }

  setVisible(v: boolean): void {
    if (this.el.hidden === !v) return;
    this.el.hidden = !v;
  }

  private place(): void {
    const pos = this.opts.get();
    this.placedFrom = pos;
    const [fx, fy] = this.panel.toBox(pos);
    const left = `${(fx * 100).toFixed(3)}%`;
    const top = `${(fy * 100).toFixed(3)}%`;
    const text = this.opts.describe
      ? this.opts.describe(pos)
      : sceneText.handleAt(this.opts.label, pos.map((v) => v.toFixed(2)).join(', '));
    const w = this.written;
    if (left !== w.left) {
      this.el.style.left = left;
      // where across its panel the handle is: the reflowed layout keeps its tag inside (deck/layout/reflow.css)
      this.el.style.setProperty('--fx', fx.toFixed(4));
    }
    if (top !== w.top) this.el.style.top = top;
    if (text !== w.text) {
      this.el.setAttribute('aria-valuetext', text);
      this.el.setAttribute('aria-valuenow', (pos[0] ?? 0).toFixed(3));
    }
    this.written = { left, top, text };
  }

  private apply(p: number[], phase: Phase): void {
    const now = this.opts.get();
    const q = p.map((v, i) => {
      if (this.opts.axis !== undefined && i !== this.opts.axis) return now[i] ?? v;
      const lo = this.opts.min?.[i] ?? -Infinity;
      const hi = this.opts.max?.[i] ?? Infinity;
      return Number.isFinite(v) ? Math.min(hi, Math.max(lo, v)) : (now[i] ?? 0);
    });
    this.opts.onMove(this.opts.constrain ? this.opts.constrain(q) : q, phase);
    this.refresh();
  }

  private readonly down = (e: PointerEvent): void => {
    // Moves are applied once a frame, at its start (Panel.defer): several pointer events in one
    // frame cost one update, and the slide writes the DOM after the frame has read its layout.
    let next: number[] | null = null;
    const flush = (): void => {
      if (!next || !this.dragging) return;
      const p = next;
      next = null;
      this.apply(p, 'move');
    };
    let offset: number[] = [];
    const started = pointerDrag(this.el, e, {
      move: (ev) => {
        if (!this.dragging) return;
        const t0 = performance.now();
        ev.preventDefault();
        const w = this.panel.fromClient(ev.clientX, ev.clientY, this.opts.get());
        next = w.map((v, i) => v + (offset[i] ?? 0));
        this.panel.defer(this, flush);
        addWork(performance.now() - t0);
      },
      end: () => {
        flush();
        this.dragging = false;
        this.opts.onMove([...this.opts.get()], 'end');
      },
    });
    if (!started) return;
    this.dragging = true;
    // Keep the grab offset so the point does not jump under the finger.
    const from = this.opts.get();
    const start = this.panel.fromClient(e.clientX, e.clientY, from);
    offset = start.map((v, i) => (from[i] ?? 0) - v);
    this.opts.onMove([...from], 'start');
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
      const p = [...this.opts.get()];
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
    this.disown();
    this.offLayout();
    this.el.removeEventListener('pointerdown', this.down);
    this.el.removeEventListener('keydown', this.key);
    this.el.remove();
  }
}

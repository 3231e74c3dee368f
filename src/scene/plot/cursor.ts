import { Dots } from '../marks/dots';
import type { Panel } from '../panel/panel';
import { Polyline } from '../marks/polyline';
import { surface } from '../theme';

/** Dots the cursor can show: one per series. */
export const CURSOR_DOTS = 16;

/**
 * A plot's cursor: the vertical line at x, a dot on each series there and a label beside the line.
 * Moved on every tick of a playing clock, so it writes into its own buffers and touches the DOM
 * only when the label's text or place changed.
 */
export class PlotCursor {
  private readonly line: Polyline;
  private readonly dots: Dots;
  private readonly label: HTMLElement;
  private text = '';
  private left = NaN;
  private n = 0;
  private readonly lineXyz = new Float32Array(6);
  private readonly xyz = new Float32Array(CURSOR_DOTS * 3);
  private readonly colors: number[] = new Array<number>(CURSOR_DOTS).fill(0);

  constructor(private readonly panel: Panel) {
    this.line = new Polyline({ capacity: 2, width: 2, color: surface().axis, opacity: 0.7, onTop: true });
    this.dots = new Dots({ capacity: CURSOR_DOTS, size: 14 });
    panel.add(this.line, this.dots);
    this.label = document.createElement('span');
    this.label.className = 'cursor-label';
    this.label.hidden = true;
    panel.overlay.append(this.label);
  }

  /** The label's text ('' shows none). */
  setText(text: string): void {
    if (text === this.text) return;
    this.text = text;
    this.label.textContent = text;
  }

  hide(): void {
    this.line.setPoints(this.lineXyz, 0);
    this.dots.setPoints(this.xyz, 0);
    this.label.hidden = true;
  }

  /** The line at world X, across the shown height; the dots follow through dot() and end(). */
  begin(X: number): void {
    const { x, y } = this.panel.shown;
    const line = this.lineXyz;
    line[0] = line[3] = X;
    line[1] = y[0];
    line[4] = y[1];
    this.line.setPoints(line, 2);
    this.n = 0;
    const fx = (X - x[0]) / (x[1] - x[0]);
    if (fx !== this.left) {
      this.left = fx;
      this.label.style.left = `${(fx * 100).toFixed(2)}%`;
      this.label.classList.toggle('cursor-label-left', fx > 0.65);
    }
    this.label.hidden = !this.text;
  }

  /** A dot at world (X, Y) in colour hex; beyond CURSOR_DOTS dots are dropped. */
  dot(X: number, Y: number, hex: number): void {
    const n = this.n;
    if (n >= CURSOR_DOTS) return;
    this.xyz[3 * n] = X;
    this.xyz[3 * n + 1] = Y;
    this.xyz[3 * n + 2] = 0;
    this.colors[n] = hex;
    this.n = n + 1;
  }

  end(): void {
    this.dots.setPoints(this.xyz, this.n, this.colors);
  }
}

import type { Panel } from '../../scene/panel/panel';
import '../../scene/panel/panel.css';
import './world-label.css';

/**
 * A text label pinned to a world position of a 2-D panel ("kink", "P′(0)"), kept in place when
 * the panel is resized. Uses the deck's `.world-label` style (26 px, haloed against the panel).
 */
export class WorldLabel {
  readonly el: HTMLElement;
  private pos: readonly number[] = [0, 0];

  constructor(
    private readonly panel: Panel,
    text: string,
    color?: string,
  ) {
    this.el = document.createElement('span');
    this.el.className = 'world-label';
    this.el.setAttribute('aria-hidden', 'true'); // the panel's describe() carries the words
    if (color) this.el.style.color = color;
    this.el.textContent = text;
    panel.overlay.append(this.el);
    panel.onLayout(() => this.place());
  }

  /** Where the label is now (world). */
  get at(): readonly number[] {
    return this.pos;
  }

  /** Move the label (and optionally change its text); non-finite positions hide it. */
  set(p: readonly number[], text?: string): void {
    this.pos = p;
    if (text !== undefined && this.el.textContent !== text) this.el.textContent = text;
    this.place();
  }

  setVisible(v: boolean): void {
    this.el.hidden = !v;
  }

  private place(): void {
    const [fx, fy] = this.panel.toBox(this.pos);
    // Outside the panel the label would float over the slide's text: hide it there.
    const ok = Number.isFinite(fx) && Number.isFinite(fy) && fx >= 0 && fx <= 1 && fy >= 0 && fy <= 1;
    this.el.style.visibility = ok ? '' : 'hidden';
    if (!ok) return;
    this.el.style.left = `${(fx * 100).toFixed(3)}%`;
    this.el.style.top = `${(fy * 100).toFixed(3)}%`;
  }
}

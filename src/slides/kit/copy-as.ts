import {
  cssLinear,
  cubicBezierFit,
  svgPathData,
  threeBezierCode,
  threeCatmullRomCode,
  type PiecewiseCubic,
  type Point,
  type SpeedProfile,
} from '../../math';
import { el } from './layout';
import './copy-as.css';
import kitText from './text';

/** One entry of a Copy as … menu: its label (may state an error) and the text it copies. */
export interface CopyItem {
  readonly label: string;
  readonly text: string;
  /** What "Copied: …" names (default: the label up to its first colon). */
  readonly short?: string;
}

/** A cubic-bezier() counts as a good fit below this largest distance error (it is offered above too, with its error). */
export const GOOD_BEZIER_FIT = 0.01;

/**
 * A speed profile: CSS linear() (error ≤ 1e-3) and the best cubic-bezier() with its largest error.
 * `name` tells two profiles of one slide apart ("CSS linear() easing, sine: …").
 */
export function easingItems(profile: SpeedProfile, name?: string): CopyItem[] {
  const lin = cssLinear(profile, 1e-3);
  const fit = cubicBezierFit(profile);
  const fits = fit.maxError <= GOOD_BEZIER_FIT ? kitText.copyAs.goodFit : kitText.copyAs.roughFit;
  const of = name ? kitText.copyAs.of(name) : '';
  return [
    {
      label: kitText.copyAs.linear(of, lin.stops, lin.maxError.toExponential(1)),
      text: lin.css,
    },
    {
      label: kitText.copyAs.cubicBezier(of, fits, fit.maxError.toFixed(3)),
      text: fit.css,
    },
  ];
}

/**
 * A curve: SVG path data (y up → down; 2-D curves only, SVG has no z), three.js Bézier segments, and
 * for Catmull-Rom its three.js curve. `name` starts each label where a slide offers several curves.
 */
export function curveItems(
  curve: PiecewiseCubic,
  catmullRom?: { points: readonly Point[]; tension: number },
  name?: string,
): CopyItem[] {
  const pre = name ? kitText.copyAs.pre(name) : '';
  const items: CopyItem[] = [
    ...(curve.dimension === 2
      ? [
          {
            label: kitText.copyAs.svg(pre),
            text: svgPathData(curve),
            short: `${pre}SVG path d`,
          },
        ]
      : []),
    {
      label: kitText.copyAs.threeBezier(pre),
      text: threeBezierCode(curve),
      short: `${pre}three.js`,
    },
  ];
  if (catmullRom)
    items.push({
      label: kitText.copyAs.threeCatmullRom(pre, catmullRom.tension),
      short: `${pre}three.js`,
      text: threeCatmullRomCode(catmullRom.points, catmullRom.tension),
    });
  return items;
}

/**
 * "Copy as …": a closed one-line menu; opening it computes the items from the slide's current state
 * (`items()`), each a button that copies its text. Where the clipboard is refused (a sandboxed frame,
 * plain http) the text is shown selected in a read-only box instead, to copy by hand.
 */
export function copyAs(parent: HTMLElement, items: () => CopyItem[]): HTMLDetailsElement {
  const box = el('details', 'copy-as', parent);
  el('summary', 'copy-as-title', box, kitText.copyAs.title);
  const list = el('div', 'copy-as-list', box);
  const status = el('p', 'copy-as-status', box);
  status.setAttribute('role', 'status');
  const shown = el('textarea', 'copy-as-text', box);
  shown.readOnly = true;
  shown.hidden = true;
  shown.setAttribute('aria-label', kitText.copyAs.textAria);
  const fill = (): void => {
    list.replaceChildren();
    status.textContent = '';
    shown.hidden = true;
    for (const item of items()) {
      const b = el('button', 'control-button copy-as-item', list, item.label);
      b.type = 'button';
      b.addEventListener('click', () => {
        shown.value = item.text;
        const fallback = (): void => {
          shown.hidden = false;
          shown.select();
          status.textContent = kitText.copyAs.noClipboard;
        };
        try {
          void navigator.clipboard.writeText(item.text).then(() => {
            shown.hidden = true;
            status.textContent = kitText.copyAs.copied(item.short ?? item.label.split(/[:：]/)[0]!);
          }, fallback);
        } catch {
          fallback();
        }
      });
    }
  };
  box.addEventListener('toggle', () => {
    if (box.open) fill();
  });
  return box;
}

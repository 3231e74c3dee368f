import type { Mode } from '../url/mode';

/**
 * How a slide is laid out on this screen: `projector`, reveal's fixed 1920x1080 slide scaled to
 * the window, or `reflow`, the slide at native CSS size in one scrolling column (phones, tablets,
 * a narrow course-page frame). The document root carries the class `layout-reflow` when reflowing
 * (deck/layout/reflow.ts); every reflow rule of the stylesheets is scoped under it.
 */
export type LayoutMode = 'projector' | 'reflow';

/** The projector slide, in slide pixels. */
export const SLIDE_WIDTH = 1920;
export const SLIDE_HEIGHT = 1080;
/**
 * The smallest text of a projector slide (tick labels, legends, readouts, toolbar buttons), in slide
 * pixels, and the least it may render at on screen: below that scale the slide is unreadable and
 * reflows instead.
 */
export const SMALLEST_SLIDE_TEXT = 24;
export const SMALLEST_SCREEN_TEXT = 14;
/** The projector scale under which the slide reflows: 14/24, about 0.58 (a 1120x630 window). */
export const MIN_PROJECTOR_SCALE = SMALLEST_SCREEN_TEXT / SMALLEST_SLIDE_TEXT;
/**
 * Width over height under which a window is "far from 16:9": a 16:9 slide would leave more than a
 * third of it empty (portrait, square, 5:4 and taller).
 */
export const MIN_PROJECTOR_ASPECT = 1.2;

/** The empty border reveal keeps around the scaled slide, as a fraction of the window. */
export function marginFor(mode: Mode): number {
  return mode === 'embed' ? 0.02 : 0.04;
}

/** The scale reveal gives the 1920x1080 slide in a `width` x `height` window with `margin` (a fraction) around it. */
export function projectorScale(width: number, height: number, margin: number): number {
  const m = Math.min(Math.max(margin, 0), 0.5);
  return Math.min((width * (1 - m)) / SLIDE_WIDTH, (height * (1 - m)) / SLIDE_HEIGHT);
}

/**
 * reveal's scale of a `width` x `height` slide in a `vw` x `vh` viewport with `margin` around it:
 * the fit, clamped to [minScale, maxScale], rounded to hundredths (reveal's layout(); the embed's
 * one-slide runtime lays the slide out with it exactly as reveal did).
 */
export function revealScale(
  vw: number,
  vh: number,
  o: { width: number; height: number; margin: number; minScale: number; maxScale: number },
): number {
  const fit = Math.min((vw * (1 - o.margin)) / o.width, (vh * (1 - o.margin)) / o.height);
  return Math.round(Math.min(Math.max(fit, o.minScale), o.maxScale) * 100) / 100;
}

/**
 * The layout for a window (or an embed's frame) of `width` x `height` CSS px in `mode`. Reflow when
 * the scaled slide's smallest text would be under 14 px, or the window is far from 16:9. The speaker
 * view and print always show the projector slide (the speaker sees what the room sees; a page is a
 * slide). A window not laid out yet (0 or not finite) keeps the projector layout.
 */
export function layoutMode(width: number, height: number, mode: Mode, margin = 0.04): LayoutMode {
  if (mode === 'speaker' || mode === 'print') return 'projector';
  if (!(width > 0) || !(height > 0) || !Number.isFinite(width) || !Number.isFinite(height))
    return 'projector';
  if (width / height < MIN_PROJECTOR_ASPECT) return 'reflow';
  return projectorScale(width, height, margin) < MIN_PROJECTOR_SCALE ? 'reflow' : 'projector';
}

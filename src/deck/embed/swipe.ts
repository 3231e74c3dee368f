/** A swipe is at least this many CSS px, more across than down (reveal's SWIPE_THRESHOLD). */
export const SWIPE_THRESHOLD = 40;

/**
 * The embed's swipes, as reveal's touch controller has them: one finger across the frame by 40 px
 * or more (more across than down) is the next step to the left, the previous to the right, once per
 * touch. A touch that starts in a `data-prevent-swipe` region (a demo's panel, a handle, a scrub
 * bar, the toolbar) or on a media control is the control's. Listeners are passive: the column
 * still scrolls under a finger.
 */
export function bindSwipe(root: HTMLElement, turn: (by: 1 | -1) => void): void {
  let start: { x: number; y: number } | null = null;
  const prevented = (t: EventTarget | null): boolean =>
    t instanceof Element &&
    (t.closest('[data-prevent-swipe]') !== null || t.matches('video[controls], audio[controls]'));
  root.addEventListener(
    'touchstart',
    (e) => {
      const t = e.touches[0];
      start = e.touches.length === 1 && t && !prevented(e.target) ? { x: t.clientX, y: t.clientY } : null;
    },
    { passive: true },
  );
  root.addEventListener(
    'touchmove',
    (e) => {
      const t = e.touches[0];
      if (!start || !t || e.touches.length !== 1) return;
      const dx = t.clientX - start.x;
      const dy = t.clientY - start.y;
      if (Math.abs(dx) <= SWIPE_THRESHOLD || Math.abs(dx) <= Math.abs(dy)) return;
      start = null; // one step per touch
      turn(dx < 0 ? 1 : -1);
    },
    { passive: true },
  );
  root.addEventListener('touchend', () => (start = null), { passive: true });
  root.addEventListener('touchcancel', () => (start = null), { passive: true });
}

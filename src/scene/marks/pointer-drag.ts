/**
 * A drag of `el` by the pointer that pressed it: the primary button or a touch only; the pointer
 * captured (the drag goes on outside the element); `dragging` on the element meanwhile; and the
 * focus the press took given back at the end, so a keyboard user's Tab focus stays and a
 * presenter's → turns the slide again. `move` and `end` get the pointer's events.
 */
export function pointerDrag(
  el: HTMLElement,
  e: PointerEvent,
  on: { move(ev: PointerEvent): void; end(ev: PointerEvent): void },
): boolean {
  if (e.button !== 0 && e.pointerType === 'mouse') return false;
  e.preventDefault();
  e.stopPropagation();
  const hadFocus = document.activeElement === el;
  el.focus({ preventScroll: true });
  el.setPointerCapture(e.pointerId);
  el.classList.add('dragging');
  const move = (ev: PointerEvent): void => on.move(ev);
  const up = (ev: PointerEvent): void => {
    el.classList.remove('dragging');
    el.removeEventListener('pointermove', move);
    el.removeEventListener('pointerup', up);
    el.removeEventListener('pointercancel', up);
    if (el.hasPointerCapture(ev.pointerId)) el.releasePointerCapture(ev.pointerId);
    on.end(ev);
    if (!hadFocus) el.blur();
  };
  el.addEventListener('pointermove', move);
  el.addEventListener('pointerup', up);
  el.addEventListener('pointercancel', up);
  return true;
}

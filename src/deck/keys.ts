/**
 * Keys the deck must leave alone because the focused control uses them (reveal.js #149: an arrow
 * in a range input would also turn the slide). Returns true when the event belongs to the control.
 */
export function keyBelongsToControl(e: KeyboardEvent): boolean {
  const t = e.target as HTMLElement | null;
  if (!t || !(t instanceof HTMLElement)) return false;
  const tag = t.tagName;
  const role = t.getAttribute('role');
  if (t.isContentEditable || tag === 'TEXTAREA') return true;
  if (tag === 'INPUT') {
    const type = (t as HTMLInputElement).type;
    if (type === 'checkbox' || type === 'radio') return e.key === ' ' || e.key === 'Enter';
    return true; // range and text inputs use arrows, Home/End, PageUp/PageDown, letters
  }
  if (tag === 'SELECT') return true;
  if (role === 'slider' || role === 'spinbutton') return e.key.startsWith('Arrow') || e.key === 'Home' || e.key === 'End' || e.key === 'PageUp' || e.key === 'PageDown' || e.key === 'Delete' || e.key === 'Backspace';
  if (tag === 'BUTTON' || tag === 'A' || tag === 'SUMMARY' || role === 'button' || role === 'tab')
    return e.key === ' ' || e.key === 'Enter';
  return false;
}

/**
 * An element of the deck's own chrome (the help overlay, the speaker panel, the study page): its
 * tag, its classes and its text, in one call. The slides have theirs in the kit (kit/layout.ts),
 * which appends to a parent and brings the kit's layout stylesheet with it.
 */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

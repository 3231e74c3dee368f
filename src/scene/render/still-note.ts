import type { Panel } from '../panel/panel';
import sceneText from '../text';

/**
 * The note under a panel's picture that says why it is a still picture: beside the drawing, in the
 * figure's flow, not over it (it would hide curves, and be unreadable on a coloured panel).
 */
export function note(p: Panel, className: string, text: string): void {
  if (p.el.querySelector(`:scope > .${className}`)) return;
  const msg = document.createElement('p');
  msg.className = className;
  msg.textContent = text;
  p.view.after(msg);
}

/** A panel drawn without its lost WebGL context (`on`), or given back to it. */
export function stillPicture(p: Panel, on: boolean): void {
  if (on) note(p, 'webgl-lost-message', sceneText.webglLost);
  else {
    p.el.querySelector(':scope > .webgl-lost-message')?.remove();
    p.view.querySelector(':scope > canvas.fallback-2d')?.remove();
  }
}

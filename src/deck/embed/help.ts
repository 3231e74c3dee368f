import { el } from '../present/dom';
import text from '../text';

/**
 * The embed's help (?): reveal's overlay DOM (`.r-overlay-help > … > .r-overlay-help-content`,
 * a table the deck fills with the embed's keys on `showhelp`, help.ts), drawn over the frame. Esc,
 * ? or its Close button close it, and the focus goes back where it was.
 */
export function helpOverlay(root: HTMLElement, onClose: () => void): { close(): void } {
  const before = document.activeElement as HTMLElement | null;
  const overlay = el('div', 'r-overlay r-overlay-help');
  overlay.setAttribute('role', 'dialog');
  overlay.setAttribute('aria-modal', 'true');
  overlay.setAttribute('aria-label', text.help.shortcuts);
  const viewport = el('div', 'r-overlay-viewport');
  const header = el('header', 'r-overlay-header');
  const closeButton = el('button', 'r-overlay-header-button r-overlay-close', text.help.closeEsc);
  closeButton.type = 'button';
  header.append(closeButton);
  const content = el('div', 'r-overlay-content');
  const help = el('div', 'r-overlay-help-content');
  help.append(el('p', 'title', text.help.shortcuts), el('table'));
  content.append(help);
  viewport.append(header, content);
  overlay.append(viewport);
  root.append(overlay);
  closeButton.focus();
  const close = (): void => {
    if (!overlay.isConnected) return;
    overlay.remove();
    onClose();
    before?.focus?.();
  };
  closeButton.addEventListener('click', close);
  return { close };
}

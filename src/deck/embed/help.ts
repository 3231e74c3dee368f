import text from '../text';
/**
 * The embed's help (?): reveal's overlay DOM (`.r-overlay-help > … > .r-overlay-help-content`,
 * a table the deck fills with the embed's keys on `showhelp`, help.ts), drawn over the frame. Esc,
 * ? or its Close button close it, and the focus goes back where it was.
 */
export function helpOverlay(root: HTMLElement, onClose: () => void): { close(): void } {
  const before = document.activeElement as HTMLElement | null;
  const overlay = document.createElement('div');
  overlay.className = 'r-overlay r-overlay-help';
  overlay.setAttribute('role', 'dialog');
  overlay.setAttribute('aria-modal', 'true');
  overlay.setAttribute('aria-label', text.help.shortcuts);
  const viewport = document.createElement('div');
  viewport.className = 'r-overlay-viewport';
  const header = document.createElement('header');
  header.className = 'r-overlay-header';
  const closeButton = document.createElement('button');
  closeButton.type = 'button';
  closeButton.className = 'r-overlay-header-button r-overlay-close';
  closeButton.textContent = text.help.closeEsc;
  header.append(closeButton);
  const content = document.createElement('div');
  content.className = 'r-overlay-content';
  const help = document.createElement('div');
  help.className = 'r-overlay-help-content';
  const title = document.createElement('p');
  title.className = 'title';
  title.textContent = text.help.shortcuts;
  help.append(title, document.createElement('table'));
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

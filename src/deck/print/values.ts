import text from '../text';
/**
 * Print: a printed page cannot be dragged or clicked, so every control of a slide is replaced by
 * what it says, in text: a slider by its value, a checkbox by ☑/☐, a group of options by the one
 * chosen, a menu by its choice, a clock bar by its time; buttons with words (actions) are left out. Handles
 * stay where they are as marks on the picture, no longer focusable.
 */
export function freezeControls(root: HTMLElement): void {
  for (const bar of root.querySelectorAll<HTMLElement>('.clock-bar')) {
    const text = bar.querySelector('.clock-value')?.textContent ?? '';
    bar.replaceWith(value(text, 'p'));
  }
  for (const fs of root.querySelectorAll('fieldset')) {
    const radios = fs.querySelectorAll<HTMLInputElement>('input[type=radio]');
    if (radios.length && ![...radios].some((r) => r.checked)) fs.append(value(text.print.noneChosen));
  }
  for (const input of root.querySelectorAll<HTMLInputElement>('input')) {
    if (input.type === 'radio') {
      // The option chosen keeps its words; the others go.
      const label = input.closest('label');
      if (!input.checked) (label ?? input).remove();
      else {
        label?.classList.add('print-chosen');
        input.remove();
      }
    } else if (input.type === 'checkbox') {
      input.replaceWith(value(input.checked ? '☑' : '☐'));
    } else if (input.type === 'range' && shownBeside(input)) {
      input.remove(); // its <output> already says the value
    } else {
      input.replaceWith(value(input.getAttribute('aria-valuetext') ?? input.value));
    }
  }
  for (const select of root.querySelectorAll('select')) {
    select.replaceWith(value(select.selectedOptions[0]?.textContent ?? select.value));
  }
  for (const area of root.querySelectorAll('textarea')) area.replaceWith(value(area.value, 'pre'));
  for (const b of root.querySelectorAll('button')) {
    // A pressed toggle is a state, and says so; a button with words is an action and is left out;
    // one without (a key's mark on a timeline) is part of the picture and stays, out of reach.
    if (b.getAttribute('aria-pressed') === 'true') b.replaceWith(value(b.textContent ?? ''));
    else if (b.textContent?.trim()) b.remove();
    else {
      b.tabIndex = -1;
      b.setAttribute('aria-hidden', 'true');
    }
  }
  for (const h of root.querySelectorAll<HTMLElement>('.handle')) {
    h.removeAttribute('tabindex');
    h.removeAttribute('role');
    h.setAttribute('aria-hidden', 'true');
  }
}

/** True when an <output> for this input shows its value. */
function shownBeside(input: HTMLInputElement): boolean {
  const outputs = input.parentElement?.querySelectorAll('output') ?? [];
  return [...outputs].some((o) => o.htmlFor.contains(input.id) && !!o.textContent);
}

function value(text: string, tag: 'span' | 'p' | 'pre' = 'span'): HTMLElement {
  const e = document.createElement(tag);
  e.className = 'print-value';
  e.textContent = text;
  return e;
}

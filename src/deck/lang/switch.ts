import { currentLang, LANGUAGES, type Lang } from '../../i18n';
import text from '../text';
import { withLangHref } from './lang';
import './switch.css';

/**
 * The language switch: one link per language, in its own name and its own language (`lang`), the
 * one shown marked `aria-current`. A link is the same page with `lang=` set, its state and place
 * kept (`href()` at the time of the click: the address the deck keeps up to date), so the switch
 * reloads into the other language exactly where the reader was.
 */
export function languageSwitch(href: () => string = () => location.href): HTMLElement {
  const nav = document.createElement('nav');
  nav.className = 'lang-switch';
  nav.setAttribute('aria-label', text.languageAria);
  nav.setAttribute('data-prevent-swipe', '');
  for (const l of LANGUAGES) {
    const a = document.createElement('a');
    a.textContent = l.name;
    a.lang = l.html;
    a.hreflang = l.html;
    const to = (): void => void (a.href = withLangHref(href(), l.code as Lang));
    to();
    a.addEventListener('pointerenter', to);
    a.addEventListener('focus', to);
    a.addEventListener('click', to); // the state changed since: the link follows it
    if (l.code === currentLang()) a.setAttribute('aria-current', 'true');
    nav.append(a);
  }
  return nav;
}

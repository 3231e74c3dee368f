import { readStored, writeStored } from './storage';
import type { ThemeName } from '../../scene/host';

const KEY = 'keyframing-theme';

/** Light by default; the system's dark preference or an earlier choice picks dark. */
export function initialTheme(): ThemeName {
  const stored = readStored(KEY);
  if (stored === 'light' || stored === 'dark') return stored;
  return window.matchMedia?.('(prefers-color-scheme: dark)').matches ? 'dark' : 'light';
}

export function applyTheme(t: ThemeName): void {
  document.documentElement.dataset.theme = t;
}

export function toggleTheme(): ThemeName {
  const next: ThemeName = document.documentElement.dataset.theme === 'dark' ? 'light' : 'dark';
  applyTheme(next);
  writeStored(KEY, next);
  return next;
}

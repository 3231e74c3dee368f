/**
 * One colour per scheme across the whole deck, from the Okabe-Ito colour-blind-safe palette.
 * On the light theme the light hues (orange, sky blue) are darkened to keep 3:1 contrast
 * against the panel, as WCAG asks of graphics; the hue, and so the scheme's identity, stays.
 */
export type Scheme =
  | 'lagrange'
  | 'linear'
  | 'hermite'
  | 'bezier'
  | 'catmullRom'
  | 'natural'
  | 'uniformU'
  | 'uniformS'
  | 'sine'
  | 'parabolic'
  | 'constant'
  | 'original'
  | 'key'
  | 'object'
  | 'accent';

const light: Record<Scheme, string> = {
  lagrange: '#c0504d', // vermillion, deepened
  linear: '#5f5f5f',
  hermite: '#0072b2', // blue
  bezier: '#a8488a', // reddish purple, deepened
  catmullRom: '#007a5a', // bluish green, deepened
  natural: '#a86400', // orange, darkened
  uniformU: '#c0504d',
  uniformS: '#0072b2',
  sine: '#a8488a', // reddish purple: sine is compared with parabolic, never with Bézier
  parabolic: '#a86400',
  constant: '#5f5f5f',
  original: '#222222',
  key: '#222222',
  object: '#d55e00',
  accent: '#a86400',
};

const dark: Record<Scheme, string> = {
  lagrange: '#ff7b5c',
  linear: '#bdbdbd',
  hermite: '#56b4e9',
  bezier: '#e38fc7',
  catmullRom: '#2fd4a0',
  natural: '#f0b000',
  uniformU: '#ff7b5c',
  uniformS: '#56b4e9',
  sine: '#e38fc7',
  parabolic: '#f0b000',
  constant: '#bdbdbd',
  original: '#f2f2f2',
  key: '#f2f2f2',
  object: '#ff9a4d',
  accent: '#f0b000',
};

export type ThemeName = 'light' | 'dark';

function currentTheme(): ThemeName {
  return document.documentElement.dataset.theme === 'dark' ? 'dark' : 'light';
}

/** The colour of a scheme in the current theme. */
export function color(s: Scheme): string {
  return (currentTheme() === 'dark' ? dark : light)[s];
}

/** Colours the canvas needs that CSS also uses: kept here so both agree. */
export function surface(): { panel: string; grid: string; axis: string; text: string; faint: string } {
  return currentTheme() === 'dark'
    ? { panel: '#1b1d22', grid: '#33363d', axis: '#9aa0a6', text: '#f2f2f2', faint: '#6b7078' }
    : { panel: '#ffffff', grid: '#e3e5e8', axis: '#555a60', text: '#1a1a1a', faint: '#a0a4aa' };
}

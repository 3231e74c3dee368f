import type { Mode } from './mode';
import { OneSlide } from './one-slide';

/**
 * The part of reveal.js's API the deck uses (deck.ts, reflow.ts, reflow-nav.ts). reveal.js satisfies
 * it in the deck, the speaker view and print; an embed, which shows one slide, gets the one-slide
 * runtime instead (one-slide.ts), so a course page's frame downloads no reveal.js.
 */
export interface DeckRuntime {
  initialize(): Promise<unknown>;
  /** `slidechanged`, `fragmentshown`, `fragmenthidden`, `resize`, `showhelp`, `overviewshown`, `overviewhidden`. */
  on(type: string, listener: (e: Event) => void): void;
  getIndices(): { h: number; f?: number };
  /** Show the fragments up to `index` (-1: none); true if anything changed. */
  navigateFragment(index?: number): boolean;
  slide(h: number): void;
  next(): void;
  prev(): void;
  isFirstSlide(): boolean;
  isLastSlide(): boolean;
  availableFragments(): { prev: boolean; next: boolean };
  isOverview(): boolean;
  configure(options: Record<string, unknown>): void;
  layout(): void;
  addKeyBinding(binding: { keyCode: number; key: string; description: string }, callback: () => void): void;
}

export type RuntimeClass = new (el: HTMLElement, options: Record<string, unknown>) => DeckRuntime;

/**
 * The runtime for a mode. reveal.js and its stylesheet are a chunk of their own, fetched here (at
 * once, when the deck starts) for every mode but the embed.
 */
export function loadRuntime(mode: Mode): Promise<RuntimeClass> {
  if (mode === 'embed') return Promise.resolve(OneSlide);
  return import('./reveal-runtime').then((m) => m.default);
}

/**
 * The part of reveal.js's API the deck uses (deck.ts, reflow.ts, reflow-nav.ts). reveal.js satisfies
 * it in the deck, the speaker view and print; an embed, which shows one slide, gets the one-slide
 * runtime instead (one-slide.ts), so a course page's frame downloads no reveal.js. Both import this
 * file; which one runs is the caller's choice (deck.ts), so neither runtime imports the other.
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

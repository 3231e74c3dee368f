import type { Stage } from '../scene/render/stage';
import { checkSpec, type ParamSpec, type ParamValues } from './kit/schema';

/** What a mounted slide gets from the deck. */
export interface SlideContext<S extends ParamSpec = ParamSpec> {
  /** The slide's demo area, below its title; the slide builds its DOM here. */
  readonly root: HTMLElement;
  /** Panels on the one shared renderer, the slide's clock, the render loop. */
  readonly stage: Stage;
  /** The slide's declared params (ranges, defaults), for controls built from them. */
  readonly spec: S;
  /** The current values of the slide's params (a fresh object after every change). */
  readonly params: ParamValues<S>;
  /**
   * Change params. Every listener (the slide's own included) hears it, so state → picture is one
   * code path. `commit` (a drag's end, a key press, a slider release) makes it an undo step and
   * schedules the permalink; during a drag leave it off.
   */
  set(patch: Partial<ParamValues<S>>, opts?: { commit?: boolean }): void;
  /** Listen for param changes from anywhere: this slide, Reset, Undo, the other window. */
  onParams(cb: (p: ParamValues<S>) => void): void;
  /** The reveal step shown (0 = the question, 1 = the first answer, ...). */
  readonly step: number;
  onStep(cb: (step: number) => void): void;
  /** Ask the deck to show reveal step `step` (a Reveal button: the same as → in the deck). */
  requestStep(step: number): void;
  readonly print: boolean;
  readonly embed: boolean;
  readonly reducedMotion: boolean;
  /** A link to another slide of the deck (the summaries use it). */
  href(id: string): string;
  /** Call when the slide's own DOM text changed in a way a screen reader should hear. */
  announce(text: string): void;
}

export interface SlideInstance {
  dispose?(): void;
}

/** A slide's demo: builds it into `ctx.root`, binds its controls, returns its teardown. */
export type Mount<S extends ParamSpec = ParamSpec> = (ctx: SlideContext<S>) => SlideInstance | void;

/**
 * What the deck knows of a slide without loading its demo (`src/slides/<id>.ts`): the deck's
 * sections, the speaker notes, the permalink's schema. The demo is `src/slides/<id>.mount.ts`,
 * a chunk of its own, loaded when the slide is shown.
 */
/** What the deck shows of a slide without its demo, in the language shown (`<id>/text.ts`, a catalogue). */
export interface SlideText {
  readonly title: string;
  /** Speaker notes: what to say, what to drag, what to ask the room (plain text, \n\n paragraphs). */
  readonly notes: string;
}

/** A slide's metadata as its `slide.ts` declares it: the words come from its catalogue (`text.ts`). */
export interface SlideDeclaration<S extends ParamSpec = ParamSpec> {
  /** Stable id: `#/<id>` opens the slide; course pages deep-link to it, so it never changes. */
  readonly id: string;
  /** The slide's title and notes (`<id>/text.ts`): read in the language shown when the deck reads them. */
  readonly text: SlideText;
  readonly params: S;
  /** Extra reveal steps after the first view: a question first, then its answer. */
  readonly steps?: number;
}

export interface SlideMeta<S extends ParamSpec = ParamSpec> extends SlideDeclaration<S> {
  /** The title in the language shown (read at the time of use, never kept). */
  readonly title: string;
  /** The speaker notes in the language shown. */
  readonly notes: string;
}

/** A slide of the registry: its metadata and the way to its demo. */
export interface Slide<S extends ParamSpec = ParamSpec> extends SlideMeta<S> {
  /** The demo's chunk, loaded once (and prefetched for the neighbours in the deck). */
  load(): Promise<Mount<S>>;
}

/**
 * Declare a slide's metadata with its params' types inferred (and its spec's cross-field rules
 * checked). Its title and notes are getters onto its catalogue, so they read the language shown.
 */
export function defineSlide<const S extends ParamSpec>(slide: SlideDeclaration<S>): SlideMeta<S> {
  checkSpec(slide.id, slide.params);
  const { text } = slide;
  return Object.freeze(
    Object.defineProperties(
      { ...slide },
      {
        title: { get: () => text.title, enumerable: true },
        notes: { get: () => text.notes, enumerable: true },
      },
    ),
  ) as SlideMeta<S>;
}

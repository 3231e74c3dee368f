import { Stage, type SharedRenderer, type StageGroup } from '../../scene/host';
import type { ParamSpec, ParamValues } from '../../slides/kit/schema';
import type { Mount, Slide, SlideContext, SlideInstance, SlideMeta } from '../../slides/types';
import { SlideState, type Source } from './state';
import deckText from '../text';

/** What the deck hears of a mounted slide's every change: which slide, its values, who changed them, whether committed. */
export type SlideChange = (
  slide: Slide<ParamSpec>,
  values: ParamValues<ParamSpec>,
  source: Source,
  committed: boolean,
) => void;

export interface MountOptions {
  shared: SharedRenderer | null;
  /** Valid values to start from (the URL codec's or the defaults). */
  initial: ParamValues<ParamSpec>;
  print: boolean;
  embed: boolean;
  reducedMotion: boolean;
  step: number;
  /** Show another reveal step of this slide (the deck moves its fragments; print shows them all). */
  requestStep: (step: number) => void;
  href: (id: string) => string;
  announce: (text: string) => void;
  /** Every change of state, with where it came from (the deck writes the URL and mirrors it). */
  onChange?: (values: ParamValues<ParamSpec>, source: Source, committed: boolean) => void;
  /** Stages sharing one page (the study view mounts several slides at once). */
  group?: StageGroup;
}

/** A slide while it is on screen (its demo loaded): its state, its stage and its own teardown. */
export class Mounted {
  readonly state: SlideState<ParamSpec>;
  readonly stage: Stage;
  private readonly instance: SlideInstance | void;
  private readonly stepListeners = new Set<(s: number) => void>();
  private step: number;

  constructor(
    readonly slide: SlideMeta<ParamSpec>,
    mount: Mount<ParamSpec>,
    readonly body: HTMLElement,
    opts: MountOptions,
  ) {
    const state = new SlideState(slide.params, opts.initial);
    this.state = state;
    this.stage = new Stage(opts.shared, {
      reducedMotion: opts.reducedMotion,
      print: opts.print,
      group: opts.group,
    });
    this.step = opts.step;
    if (opts.onChange) state.listen(opts.onChange);
    const currentStep = (): number => this.step;
    const ctx: SlideContext<ParamSpec> = {
      root: body,
      stage: this.stage,
      spec: slide.params,
      get params() {
        return state.values;
      },
      set: (patch, o) => state.set(patch, !!o?.commit),
      onParams: (cb) => void state.listen((v) => cb(v)),
      get step() {
        return currentStep();
      },
      onStep: (cb) => void this.stepListeners.add(cb),
      requestStep: opts.requestStep,
      print: opts.print,
      embed: opts.embed,
      reducedMotion: opts.reducedMotion,
      href: opts.href,
      announce: opts.announce,
    };
    body.replaceChildren();
    try {
      this.instance = mount(ctx);
    } catch (err) {
      // A slide that fails must not take the deck down: say so where its demo would be.
      console.error(`slide ${slide.id} failed to mount`, err);
      const p = document.createElement('p');
      p.className = 'mount-error';
      p.textContent = deckText.demoStartFailed(err instanceof Error ? err.message : String(err));
      body.append(p);
      this.instance = undefined;
    }
    this.stage.invalidate();
  }

  /** Hear each step change of the slide (the deck's own step buttons). */
  onStep(cb: (s: number) => void): void {
    this.stepListeners.add(cb);
  }

  get currentStep(): number {
    return this.step;
  }

  setStep(step: number): void {
    if (step === this.step) return;
    this.step = step;
    for (const cb of this.stepListeners) cb(step);
    this.stage.invalidate();
  }

  dispose(keepDom = false): void {
    try {
      this.instance?.dispose?.();
    } catch (err) {
      console.error(`slide ${this.slide.id} failed to dispose`, err);
    }
    this.state.dispose();
    this.stepListeners.clear();
    this.stage.dispose(keepDom);
    if (!keepDom) this.body.replaceChildren();
  }
}

import type { SharedRenderer } from '../../scene/host';
import type { ParamSpec, ParamValues } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';
import { slideToolbar, stepButtons } from './chrome';
import { embedSnippet, formatHash, serializeParams } from '../url/codec';
import { viewLink } from '../url/study-route';
import type { Location } from '../url/location';
import { Mounted, type SlideChange } from '../state/mount';
import text from '../text';

/**
 * The one slide on screen: mounts it into its section with its toolbar, disposes the one before,
 * and reports every change of its state (to the permalink and the other window).
 */
export class CurrentSlide {
  mounted: Mounted | null = null;

  constructor(
    private readonly o: {
      bodies: Map<string, HTMLElement>;
      shared: SharedRenderer | null;
      embed: boolean;
      reducedMotion: boolean;
      announce: (text: string) => void;
      location: Location;
      /** The reveal step now shown, and a way to show another. */
      step: () => number;
      stepTo: (step: number) => void;
      onChange: SlideChange;
    },
  ) {}

  get id(): string | null {
    return this.mounted?.slide.id ?? null;
  }

  /** The state on screen as a permalink query. */
  query(): string {
    const m = this.mounted;
    return m ? serializeParams(m.slide.params, m.state.values) : '';
  }

  /** The latest slide asked for: a demo that arrives after another slide was asked for is not mounted. */
  private asked = 0;

  /**
   * Show `slide` with `initial` values: the slide before is given back at once, the demo's chunk is
   * fetched (the first time), and it is mounted unless another slide was asked for meanwhile.
   * Resolves with the mounted slide, or null when it was overtaken or its chunk could not be fetched.
   */
  async show(slide: Slide<ParamSpec>, initial: ParamValues<ParamSpec>): Promise<Mounted | null> {
    const ticket = ++this.asked;
    this.mounted?.dispose();
    this.mounted = null;
    const body = this.o.bodies.get(slide.id)!;
    let mount;
    try {
      mount = await slide.load();
    } catch (err) {
      if (ticket === this.asked) unavailable(body, err);
      return null;
    }
    if (ticket !== this.asked) return null;
    const m = new Mounted(slide, mount, body, {
      shared: this.o.shared,
      initial,
      print: false,
      embed: this.o.embed,
      reducedMotion: this.o.reducedMotion,
      step: this.o.step(),
      requestStep: this.o.stepTo,
      href: (id) => formatHash(id, ''),
      announce: this.o.announce,
      onChange: (values, source, committed) => this.o.onChange(slide, values, source, committed),
    });
    this.mounted = m;
    const loc = this.o.location;
    const bar = slideToolbar(this.o.embed, {
      reset: () => m.state.reset(),
      link: () => loc.link(),
      embedCode: () => embedSnippet(location.href, slide.id, this.query(), slide.title),
      json: () => JSON.stringify(m.state.values, null, 2),
      fullLecture: () => loc.link(),
      study: () => viewLink(location.href, 'study', slide.id, this.query()),
    });
    // Embedded, a stepped slide (predict, then reveal) gets Back and Next: there are no arrows.
    if (this.o.embed && (slide.steps ?? 0) > 0)
      bar.prepend(
        stepButtons(slide.steps ?? 0, {
          step: () => m.currentStep,
          stepTo: this.o.stepTo,
          onStep: (cb) => m.onStep(cb),
        }),
      );
    body.append(bar);
    document.documentElement.dataset.slide = slide.id;
    return m;
  }

  dispose(): void {
    this.asked++;
    this.mounted?.dispose();
    this.mounted = null;
  }
}

/** Say where the demo would be that it could not be fetched (offline, or a new build replaced the old). */
function unavailable(body: HTMLElement, err: unknown): void {
  console.error("a slide's demo could not be loaded", err);
  const p = document.createElement('p');
  p.className = 'mount-error';
  p.textContent = text.demoLoadFailed;
  body.replaceChildren(p);
}

import type { SharedRenderer } from '../scene/host';
import type { ParamSpec, ParamValues } from '../slides/kit/schema';
import type { Slide } from '../slides/types';
import { slideToolbar } from './chrome';
import { embedSnippet, formatHash, serializeParams } from './codec';
import type { Location } from './location';
import { Mounted } from './mount';
import type { Source } from './state';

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
      /** The reveal step now shown. */
      step: () => number;
      onChange: (slide: Slide<ParamSpec>, values: ParamValues<ParamSpec>, source: Source, committed: boolean) => void;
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

  show(slide: Slide<ParamSpec>, initial: ParamValues<ParamSpec>): Mounted {
    this.mounted?.dispose();
    this.mounted = null;
    const body = this.o.bodies.get(slide.id)!;
    const m = new Mounted(slide, body, {
      shared: this.o.shared,
      initial,
      print: false,
      embed: this.o.embed,
      reducedMotion: this.o.reducedMotion,
      step: this.o.step(),
      href: (id) => formatHash(id, ''),
      announce: this.o.announce,
      onChange: (values, source, committed) => this.o.onChange(slide, values, source, committed),
    });
    this.mounted = m;
    const loc = this.o.location;
    body.append(
      slideToolbar(this.o.embed, {
        reset: () => m.state.reset(),
        link: () => loc.link(),
        embedCode: () => embedSnippet(location.href, slide.id, this.query(), slide.title),
        fullLecture: () => loc.link(),
      }),
    );
    document.documentElement.dataset.slide = slide.id;
    return m;
  }

  dispose(): void {
    this.mounted?.dispose();
    this.mounted = null;
  }
}

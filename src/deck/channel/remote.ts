import type { ParamSpec } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';
import { ClockMirror } from './clock-sync';
import type { Mounted } from '../state/mount';
import { Sync } from './sync';

/**
 * The other window of the pair (speaker view ⇄ projector) as the deck sees it: what arrives over
 * `sync.ts` is applied to this window's slide, step, values and clocks, and what is applied is not
 * echoed back (`applying`). A message for the slide being mounted waits for the next frame.
 */
export class RemoteWindow {
  readonly sync: Sync;
  /** Play, pause, scrub, loop and speed of the slide's clocks (the clock is not in the params). */
  readonly clocks: ClockMirror;
  /** True while a message from the other window is applied. */
  applying = false;

  constructor(
    key: string | null,
    private readonly o: {
      slides: readonly Slide<ParamSpec>[];
      /** The slide on screen, mounted (null while none is). */
      mounted: () => Mounted | null;
      /** The slide reveal shows (mounted or still mounting). */
      shownId: () => string | undefined;
      slideTo: (index: number) => void;
      step: () => number;
      stepTo: (step: number) => void;
    },
  ) {
    const indexOf = (id: string): number => o.slides.findIndex((s) => s.id === id);
    // At most one message of each kind per frame, the latest (sync.ts); `false`: again next frame.
    this.sync = new Sync(
      (m) => {
        this.applying = true;
        try {
          const mounted = o.mounted();
          const here = mounted?.slide.id ?? null;
          if (m.type === 'slide') {
            if (indexOf(m.id) < 0) return true; // not ours (Sync drops these already): never slide 1
            if (m.id !== here) o.slideTo(indexOf(m.id));
            o.stepTo(m.step);
          } else if (m.type === 'params') {
            if (m.id === here) mounted?.state.replace(m.values, 'remote', true);
            else if (m.id === o.shownId()) return false; // still mounting
          } else if (m.type === 'clock') {
            if (m.id === here && mounted) this.clocks.apply(mounted, m.index, m.state);
            else if (m.id === o.shownId()) return false; // still mounting
          } else if (m.type === 'hello') {
            if (!mounted) return false;
            this.sync.slide(mounted.slide.id, o.step());
            this.sync.params(mounted.slide.id, mounted.state.values);
            this.clocks.sendAll(mounted);
          }
          return true;
        } finally {
          this.applying = false;
        }
      },
      { key, knows: (id) => indexOf(id) >= 0 },
    );
    this.clocks = new ClockMirror(
      (id, index, state) => {
        if (!this.applying) this.sync.sendClock(id, index, state);
      },
      () => this.sync.paired,
    );
  }
}

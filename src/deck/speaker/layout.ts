import type { ParamSpec } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';
import type { OverviewPictures } from '../present/overview';
import { buildSpeakerPanel, type SpeakerPanel } from './speaker';
import text from '../text';

/**
 * The speaker view's page: the live slide (reveal's root, `reveal`) beside the speaker panel. A
 * speaker view opened by hand (no pairing key in its address) says how to get a paired one.
 */
export function mountSpeakerView(host: HTMLElement, reveal: HTMLElement, paired: boolean): SpeakerPanel {
  const wrap = document.createElement('div');
  wrap.className = 'speaker-layout';
  const stageBox = document.createElement('div');
  stageBox.className = 'speaker-current';
  stageBox.append(reveal);
  const speaker = buildSpeakerPanel();
  if (!paired) {
    const lone = document.createElement('p');
    lone.className = 'speaker-unpaired';
    lone.textContent = text.speaker.unpaired;
    speaker.el.prepend(lone);
  }
  wrap.append(stageBox, speaker.el);
  host.append(wrap);
  return speaker;
}

/** How long the presenter stays on a slide before the next one's picture is drawn. */
const SETTLE_MS = 300;

/**
 * The next slide as a picture in the speaker panel, drawn once the presenter stays on a slide a
 * moment (paging through quickly draws none of the pictures passed over), through the overview's
 * cache of still copies.
 */
export class NextSlidePicture {
  private timer = 0;
  private upcoming: Slide<ParamSpec> | null = null;

  constructor(
    private readonly speaker: SpeakerPanel,
    private readonly pictures: OverviewPictures,
    /** A slide's body: its classes and inline style (its layout) go with the still copy of its children. */
    private readonly bodyOf: (id: string) => HTMLElement | undefined,
  ) {}

  /** The slide after the one now shown is `upcoming` (null: the last slide). */
  follow(upcoming: Slide<ParamSpec> | null): void {
    this.upcoming = upcoming;
    window.clearTimeout(this.timer);
    if (!upcoming) return;
    this.timer = window.setTimeout(
      () =>
        void this.pictures.still(upcoming).then((still) => {
          const body = this.bodyOf(upcoming.id);
          this.speaker.nextPicture(
            upcoming.id,
            still,
            body && { className: body.className, style: body.style.cssText },
          );
        }),
      SETTLE_MS,
    );
  }

  /** Draw the picture anew (the theme changed: the cached copies had the old colours). */
  redraw(): void {
    this.follow(this.upcoming);
  }
}

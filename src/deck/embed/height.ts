import { SLIDE_HEIGHT, SLIDE_WIDTH } from '../layout/layout-mode';

/**
 * Auto-height for an embed (`?embed&resize=<origin>`): tells the course page how tall the frame
 * should be, as `{ type: 'keyframing:height', height }` (CSS px), posted to that origin only
 * (resize-origin.ts). Reflowing, the height is the slide's column; on the projector layout it is
 * the 16:9 slide at the frame's width, so the answer depends on the width alone and setting it
 * cannot make the frame switch layout back and forth. Posted when it changes by a pixel or more.
 */
export function postEmbedHeight(
  origin: string,
  o: { reflowing: () => boolean; margin: number },
): { update(): void } {
  let sent = -1;
  let frame = 0;
  const measure = (): number => {
    if (!o.reflowing()) return Math.ceil((window.innerWidth * SLIDE_HEIGHT) / SLIDE_WIDTH / (1 - o.margin));
    const section = document.querySelector<HTMLElement>('.reveal .slides > section.present');
    // The unknown-slide notice's band above the column (deck/url/unknown-slide.ts) takes its room too.
    const band =
      parseFloat(
        getComputedStyle(document.querySelector('.has-unknown-slide') ?? document.body).getPropertyValue(
          '--unknown-slide-band',
        ),
      ) || 0;
    return section ? Math.ceil(section.getBoundingClientRect().height + band) : 0;
  };
  const send = (): void => {
    frame = 0;
    const height = measure();
    if (height <= 0 || Math.abs(height - sent) < 1) return;
    sent = height;
    window.parent.postMessage({ type: 'keyframing:height', height }, origin);
  };
  const update = (): void => {
    if (!frame) frame = requestAnimationFrame(send);
  };
  // The column grows and shrinks with its content (a revealed answer, KaTeX arriving, a resize).
  const observer = new ResizeObserver(update);
  const slides = document.querySelector('.reveal .slides');
  const watch = (): void => {
    observer.disconnect();
    if (slides) for (const s of slides.children) observer.observe(s);
  };
  watch();
  window.addEventListener('resize', update);
  return {
    update() {
      watch();
      update();
    },
  };
}

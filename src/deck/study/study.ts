import { sharedRenderer, StageGroup, type SharedRenderer } from '../../scene/host';
import type { ParamSpec } from '../../slides/kit/schema';
import { slides } from '../../slides/index';
import type { Slide } from '../../slides/types';
import { formatHash, parseParams } from '../url/codec';
import { bindDeckKeys } from '../present/keyboard';
import { Location, type Place } from '../url/location';
import { announcer } from '../present/sections';
import { buildStudyPage } from './page';
import { StudyMounts } from './mounts';
import { viewLink } from '../url/study-route';
import { applyTheme, initialTheme, toggleTheme } from '../present/theme';
import { UnknownSlideSlot } from '../url/unknown-slide';
import studyText from './text';

/** The line, as a fraction of the window's height from its top, whose section is "being read". */
const READING_LINE = 0.35;
/** A section a link named is held at the top until nothing moved it for this long (at most PIN_MAX_MS). */
const PIN_STILL_MS = 800;
const PIN_MAX_MS = 8000;

/**
 * The study view (`?view=study`): the whole lecture as one scrolling page, in lecture order. Each
 * slide is a section with its demo (mounted near the window, given back far from it, all through
 * the one WebGL context) and its notes. The address follows the reading position (`#/<id>?<state>`,
 * replaced, never pushed), and `#/<id>` opens the page at that section with that state.
 */
export function startStudy(): void {
  const html = document.documentElement;
  html.dataset.mode = 'study';
  // Slides are laid out at native size here, never scaled: the reflowing layout's rules apply.
  html.classList.add('study', 'layout-reflow');
  applyTheme(initialTheme());
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
  let main = document.getElementById('deck');
  if (!main) {
    main = document.createElement('main');
    document.body.append(main);
  }
  const page = buildStudyPage(slides, main);
  const announce = announcer(main);
  let shared: SharedRenderer | null;
  try {
    shared = sharedRenderer();
  } catch {
    shared = null;
  }
  const group = new StageGroup(shared);
  const byId = (id: string | null): Slide<ParamSpec> | undefined => slides.find((s) => s.id === id);

  let reading: string | null = null;
  const loc: Location = new Location({
    replaceOnly: true,
    current: () => (reading ? { id: reading, query: mounts.query(reading) } : null),
    onNavigate: (p) => {
      if (go(p, true)) notice.clear();
      else if (p.asked !== '') announce(notice.show(p.asked, false), true);
    },
  });
  // An address that names no slide: said on the page, with the nearest id as a link, as in the
  // deck. The link replaces the address (the study view never pushes history) and so goes there.
  const notice = new UnknownSlideSlot(
    main,
    slides.map((s) => s.id),
    {
      follow: (id) => location.replace(formatHash(id, '')),
      instead: studyText.instead,
      // In the column, never over it: on arrival at the top of the page, above the lecture's
      // title (the contents can push the first section below the window); later before the
      // section being read, scrolled to, so that section follows just below it.
      place: (el) => {
        const at = reading ? page.sections.get(reading) : null;
        const title = document.querySelector('.study-title');
        if (at) main.insertBefore(el, at);
        else if (title) title.before(el);
        else main.prepend(el);
        if (at) el.scrollIntoView({ block: 'start' });
      },
    },
  );
  const mounts: StudyMounts = new StudyMounts({
    slides,
    bodies: page.bodies,
    shared,
    group,
    reducedMotion,
    announce,
    link: (id, query) => viewLink(location.href, 'study', id, query),
    onChange: (slide, _values, _source, committed) => {
      if (committed && slide.id === reading) {
        loc.schedule();
        followLinks();
      }
    },
  });

  /** The switch back to the slides opens the slide being read, in its state. */
  const followLinks = (): void => {
    page.slidesLink.href = reading
      ? viewLink(location.href, 'slides', reading, mounts.query(reading))
      : viewLink(location.href, 'slides', slides[0]!.id, '');
  };
  const readAt = (id: string): void => {
    if (id === reading) return;
    page.tocLinks.get(reading ?? '')?.removeAttribute('aria-current');
    reading = id;
    page.tocLinks.get(id)?.setAttribute('aria-current', 'location');
    html.dataset.slide = id;
    loc.write(false);
    followLinks();
  };
  const line = new IntersectionObserver(
    (entries) => {
      for (const e of entries) if (e.isIntersecting) readAt((e.target as HTMLElement).dataset.slide!);
    },
    { rootMargin: `-${READING_LINE * 100}% 0px -${(1 - READING_LINE) * 100 - 0.5}% 0px` },
  );
  for (const s of page.sections.values()) line.observe(s);

  /** Go to the section a link names, with the state it names (a link without state keeps the section's). */
  const go = (p: Place, focus: boolean): boolean => {
    const slide = byId(p.id);
    const section = slide && page.sections.get(slide.id);
    if (!slide || !section) return false;
    if (p.query !== '') mounts.setValues(slide.id, parseParams(slide.params, p.query), 'url');
    pin(section);
    readAt(slide.id);
    if (focus) section.querySelector<HTMLElement>('h2')?.focus({ preventScroll: true });
    return true;
  };

  /**
   * Scroll to `section` and keep it there until the page holds still: the demos around it mount as
   * it comes into view and change the heights above it. The student's own scrolling (wheel, touch,
   * keys, a click) lets go at once.
   */
  let pinned: HTMLElement | null = null;
  let lastMove = 0;
  let pinStart = 0;
  const letGo = (): void => void (pinned = null);
  for (const t of ['wheel', 'touchstart', 'keydown', 'pointerdown'] as const)
    window.addEventListener(t, letGo, { passive: true });
  const pin = (section: HTMLElement): void => {
    section.scrollIntoView({ block: 'start' });
    const first = !pinned;
    pinned = section;
    pinStart = lastMove = performance.now();
    if (!first) return;
    const hold = (now: number): void => {
      if (!pinned) return;
      const margin = parseFloat(getComputedStyle(pinned).scrollMarginTop) || 0;
      if (Math.abs(pinned.getBoundingClientRect().top - margin) > 1) {
        pinned.scrollIntoView({ block: 'start' });
        lastMove = now;
      }
      if (now - lastMove < PIN_STILL_MS && now - pinStart < PIN_MAX_MS) requestAnimationFrame(hold);
      else pinned = null;
    };
    requestAnimationFrame(hold);
  };

  bindDeckKeys({
    undo: () => (reading ? (mounts.get(reading)?.state.undo() ?? false) : false),
    theme: () => {
      toggleTheme();
      mounts.remountAll();
    },
    clock: () => (reading ? mounts.get(reading)?.stage.clocks[0] : undefined),
    active: () => true,
    announce,
  });
  installStudyProbe(mounts, group, shared, () => reading);

  const first = loc.read();
  const deepLinked = go(first, false);
  if (!deepLinked && first.asked) announce(notice.show(first.asked, true), true);
  followLinks();
  loc.bind();
  void whenMounted(mounts, deepLinked ? first.id! : null).then(async () => {
    // Ready once the page holds still: the section a link named is in place.
    while (pinned) await new Promise((r) => requestAnimationFrame(r));
    html.dataset.ready = '1';
  });
}

/** Resolves once demo `id` is mounted (or at once for null), giving up after about ten seconds. */
async function whenMounted(mounts: StudyMounts, id: string | null): Promise<void> {
  for (let i = 0; i < 600 && id && !mounts.get(id); i++) await new Promise((r) => requestAnimationFrame(r));
  await new Promise((r) => requestAnimationFrame(r));
}

/** `window.__study`, read-only, for the browser tests and `npm run perf`. */
function installStudyProbe(
  mounts: StudyMounts,
  group: StageGroup,
  shared: SharedRenderer | null,
  reading: () => string | null,
): void {
  const copy = <T>(v: T): T => JSON.parse(JSON.stringify(v)) as T;
  Object.defineProperty(window, '__study', {
    value: Object.freeze({
      sections: () => slides.map((s) => s.id),
      mounted: () => mounts.ids(),
      reading: () => reading(),
      stages: () => group.size,
      log: () => ({ ...mounts.log }),
      params: (id: string) => {
        const m = mounts.get(id);
        return m ? copy(m.state.values) : null;
      },
      step: (id: string) => mounts.get(id)?.currentStep ?? null,
      playing: (id: string) => mounts.get(id)?.stage.clocks.some((c) => c.playing) ?? false,
      memory: () => ({ ...(shared?.renderer?.info.memory ?? { geometries: 0, textures: 0 }) }),
      hasWebGL: () => !!shared?.renderer,
    }),
  });
}

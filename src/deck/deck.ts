import Reveal from 'reveal.js';
import { sharedRenderer, type SharedRenderer } from '../scene/host';
import type { ParamSpec } from '../slides/kit/schema';
import { slides as allSlides } from '../slides/index';
import type { Slide } from '../slides/types';
import { parseParams } from './codec';
import { studyHelpLine } from './chrome';
import { ClockMirror } from './clock-sync';
import { CurrentSlide } from './current';
import { bindDeckKeys, DECK_KEYS } from './keyboard';
import { bindLayoutMode } from './reflow';
import { reflowNav } from './reflow-nav';
import { postEmbedHeight } from './embed-height';
import { parseResizeOrigin } from './resize-origin';
import { Location, type Place } from './location';
import { modeFromSearch } from './mode';
import { OverviewPictures } from './overview';
import { printAll, printWithNotes } from './print';
import { isPortrait, marginFor, revealOptions, slideSize } from './reveal-options';
import { announcer, buildSections } from './sections';
import { buildSpeakerPanel, type SpeakerPanel } from './speaker';
import { Sync } from './sync';
import { installProbe } from './probe';
import { installReporter } from './report';
import { initialTheme, applyTheme, toggleTheme } from './theme';
import { viewLink } from './study-route';
import { defaults } from './values';

/** Start the lecture in the mode the URL asks for: wires the deck's controllers together. */
export function startDeck(): void {
  const mode = modeFromSearch(location.search);
  const html = document.documentElement;
  html.dataset.mode = mode;
  applyTheme(initialTheme());
  installReporter(mode === 'embed', location.search);
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

  const loc: Location = new Location({
    replaceOnly: mode === 'embed',
    current: (): { id: string; query: string } | null => (current.id ? { id: current.id, query: current.query() } : null),
    onNavigate: (p) => navigate(p),
  });
  const first = loc.read();
  // An embed holds its one slide only.
  const deckSlides: readonly Slide<ParamSpec>[] =
    mode === 'embed' ? [allSlides.find((s) => s.id === first.id) ?? allSlides[0]!] : allSlides;
  const indexOf = (id: string | null): number => deckSlides.findIndex((s) => s.id === id);

  const host = document.getElementById('deck') ?? document.body;
  const { reveal, bodies } = buildSections(deckSlides);
  let speaker: SpeakerPanel | null = null;
  if (mode === 'speaker') {
    const wrap = document.createElement('div');
    wrap.className = 'speaker-layout';
    const stageBox = document.createElement('div');
    stageBox.className = 'speaker-current';
    stageBox.append(reveal);
    speaker = buildSpeakerPanel();
    wrap.append(stageBox, speaker.el);
    host.append(wrap);
  } else host.append(reveal);
  const nav = mode === 'deck' ? reflowNav(host, deckSlides.length) : null;
  const announce = announcer(host);

  let shared: SharedRenderer | null = null;
  try {
    shared = sharedRenderer();
  } catch {
    shared = null;
  }

  html.classList.toggle('portrait', mode !== 'print' && isPortrait());
  // Reflowing (phones, narrow frames) or the scaled projector slide; re-decided on every resize.
  const layout = bindLayoutMode(mode, () => {
    current.mounted?.stage.invalidate();
    height?.update();
  });
  const openSpeaker = (): void => {
    window.open(`${location.pathname}?speaker${location.hash}`, 'keyframing-speaker', 'popup,width=1400,height=820');
  };
  const deck = new Reveal(reveal, revealOptions(mode, openSpeaker, layout.current() === 'reflow'));
  layout.attach(deck);
  nav?.bind(deck);
  const resizeOrigin = mode === 'embed' ? parseResizeOrigin(location.search) : null;
  const height = resizeOrigin
    ? postEmbedHeight(resizeOrigin, { reflowing: () => layout.current() === 'reflow', margin: marginFor(mode) })
    : null;
  // A reflowed slide scrolls: the panels move on the page and the canvas behind them must follow.
  document.addEventListener('scroll', () => current.mounted?.stage.invalidate(), { capture: true, passive: true });
  const stepOfDeck = (): number => {
    const f = deck.getIndices().f;
    return typeof f === 'number' ? f + 1 : 0;
  };
  /** Show reveal step `step` of the slide on screen (step 0: no fragment shown). */
  const deckStepTo = (step: number): void => {
    if (stepOfDeck() !== step) deck.navigateFragment(step - 1);
  };

  // Messages from the other window are applied without being echoed back.
  let applyingRemote = false;
  const sync = new Sync((m) => {
    applyingRemote = true;
    try {
      if (m.type === 'slide' && indexOf(m.id) >= 0) {
        if (m.id !== current.id) deck.slide(indexOf(m.id));
        deckStepTo(m.step);
      } else if (m.type === 'params' && m.id === current.id) {
        current.mounted?.state.replace(m.values, 'remote', true);
      } else if (m.type === 'clock' && m.id === current.id && current.mounted) {
        clocks.apply(current.mounted, m.index, m.state);
      } else if (m.type === 'hello' && current.mounted) {
        sync.slide(current.mounted.slide.id, stepOfDeck());
        sync.params(current.mounted.slide.id, current.mounted.state.values);
        clocks.sendAll(current.mounted);
      }
    } finally {
      applyingRemote = false;
    }
  });

  // Play, pause, scrub, loop and speed of the slide's clocks mirror too (the clock is not in the params).
  const clocks = new ClockMirror((id, index, state) => {
    if (!applyingRemote) sync.clock(id, index, state);
  });

  const current: CurrentSlide = new CurrentSlide({
    bodies,
    shared,
    embed: mode === 'embed',
    reducedMotion,
    announce,
    location: loc,
    step: stepOfDeck,
    stepTo: (step) => deckStepTo(step),
    onChange: (slide, values, source, committed) => {
      if (source !== 'remote' && !applyingRemote) sync.params(slide.id, values);
      if (committed) loc.schedule();
    },
  });
  const thumbnails = new OverviewPictures({ slides: deckSlides, bodies, shared, current: () => current.mounted });
  installProbe({ shared, current: () => current.mounted, ids: () => deckSlides.map((s) => s.id), goTo: (id) => goTo(id) });

  /** The slide last asked for, mounted (what `goTo` waits for). */
  let shown: Promise<unknown> = Promise.resolve();
  const goTo = (id: string): Promise<unknown> => {
    const i = indexOf(id);
    if (i >= 0) deck.slide(i);
    return shown;
  };
  /** The neighbours' demos are fetched ahead, so → shows the next slide without waiting. */
  const prefetch = (i: number): void => {
    for (const j of [i + 1, i - 1]) void deckSlides[j]?.load().catch(() => undefined);
  };

  /** Mount the slide reveal now shows, with the URL's state when the URL names it. */
  const onSlideChanged = (): void => {
    const i = deck.getIndices().h;
    const slide = deckSlides[i];
    if (!slide || current.id === slide.id) return;
    const here = loc.read();
    const initial = here.id === slide.id ? parseParams(slide.params, here.query) : defaults(slide.params);
    shown = current.show(slide, initial).then((m) => {
      if (!m) return;
      clocks.watch(m);
      // A slide change is a history entry; a link's state is written back as it is shown (canonical).
      loc.write(here.id !== slide.id);
      prefetch(i);
      if (deck.isOverview()) void thumbnails.show(); // the selection moved: the slide left becomes a thumbnail
      // The speaker view shows the next slide as a picture, drawn once it is this slide's turn to wait.
      const upcoming = deckSlides[i + 1];
      if (speaker && upcoming) void thumbnails.still(upcoming).then((still) => speaker?.nextPicture(upcoming.id, still));
      height?.update();
    });
    speaker?.show(slide, deckSlides[i + 1] ?? null);
    nav?.update();
    if (!applyingRemote) sync.slide(slide.id, stepOfDeck());
    announce(`Slide ${i + 1} of ${deckSlides.length}: ${slide.title}`);
  };
  const onStepChanged = (): void => {
    nav?.update();
    height?.update();
    if (!current.mounted) return;
    current.mounted.setStep(stepOfDeck());
    if (!applyingRemote) sync.slide(current.mounted.slide.id, stepOfDeck());
  };
  /** Back, Forward or an edited hash: another slide, or the same slide in another state. */
  const navigate = (p: Place): void => {
    if (p.id && p.id !== current.id) goTo(p.id);
    else if (current.mounted && p.id === current.id)
      current.mounted.state.replace(parseParams(current.mounted.slide.params, p.query), 'url');
  };

  deck.on('slidechanged', onSlideChanged);
  deck.on('fragmentshown', onStepChanged);
  deck.on('fragmenthidden', onStepChanged);
  deck.on('resize', () => current.mounted?.stage.invalidate());
  // Reveal's help (?) lists the keys; under them, the way to the study view at this slide.
  deck.on('showhelp', () =>
    document.querySelector('.r-overlay-help-content')?.append(studyHelpLine(viewLink(location.href, 'study', current.id ?? allSlides[0]!.id, current.query()))),
  );
  deck.on('overviewshown', () => {
    html.classList.add('overview');
    void thumbnails.show();
  });
  deck.on('overviewhidden', () => {
    html.classList.remove('overview');
    thumbnails.hide();
    current.mounted?.stage.invalidate();
  });
  window.addEventListener('resize', () => {
    const p = mode !== 'print' && isPortrait();
    if (p === html.classList.contains('portrait')) return;
    html.classList.toggle('portrait', p);
    deck.configure(slideSize(p));
  });
  bindDeckKeys({
    undo: () => current.mounted?.state.undo() ?? false,
    theme: () => {
      toggleTheme();
      const m = current.mounted;
      // Colours are read at mount: remount the slide in its current state, and draw thumbnails anew.
      thumbnails.clear();
      const slide = deckSlides[indexOf(m?.slide.id ?? null)];
      if (m && slide) shown = current.show(slide, m.state.values).then((again) => again && clocks.watch(again));
    },
    clock: () => current.mounted?.stage.clocks[0],
    active: () => mode !== 'embed' || document.hasFocus(),
    announce,
  });

  void deck.initialize().then(async () => {
    // Reveal reads out each slide's whole text in its own live region; ours says it once, briefly.
    const status = reveal.querySelector('.aria-status');
    status?.setAttribute('aria-live', 'off');
    status?.setAttribute('aria-hidden', 'true');
    // Listed in reveal's help (?); our handler acts first. This also takes J, K, L away from
    // reveal's vi-style navigation: here they drive the clock.
    for (const k of DECK_KEYS) deck.addKeyBinding(k, () => undefined);
    if (mode === 'print') {
      void printAll(deckSlides, bodies, shared, printWithNotes(location.search)).then(() => (html.dataset.printReady = '1'));
      return;
    }
    const start = Math.max(0, indexOf(first.id));
    if (deck.getIndices().h !== start) deck.slide(start);
    onSlideChanged();
    await shown;
    if (first.asked && indexOf(first.id) < 0 && mode !== 'embed') {
      announce(`There is no slide called “${first.asked}”; showing the first slide.`, true);
    }
    loc.bind();
    if (mode === 'speaker') sync.hello();
    html.dataset.ready = '1';
  });
}

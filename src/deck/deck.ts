import { sharedRenderer, type SharedRenderer } from '../scene/host';
import type { ParamSpec } from '../slides/kit/schema';
import { slides as allSlides } from '../slides/index';
import type { Slide } from '../slides/types';
import { formatHash, parseParams } from './url/codec';
import { CurrentSlide } from './present/current';
import { fillHelp } from './present/help';
import { bindDeckKeys, DECK_KEYS } from './present/keyboard';
import { bindLayoutMode } from './layout/reflow';
import { reflowNav } from './layout/reflow-nav';
import { postEmbedHeight } from './embed/height';
import type { RuntimeClass } from './present/runtime';
import { OneSlide } from './embed/one-slide';
import { parseResizeOrigin } from './embed/resize-origin';
import { Location, type Place } from './url/location';
import { modeFromSearch, type Mode } from './url/mode';
import { OverviewPictures } from './present/overview';
import { printAll, printWithNotes } from './print/print';
import { revealOptions } from './present/reveal-options';
import { marginFor } from './layout/layout-mode';
import { announcer, buildSections } from './present/sections';
import { RemoteWindow } from './channel/remote';
import { mountSpeakerView, NextSlidePicture } from './speaker/layout';
import { newPairKey, pairKeyFromSearch, storedPairKey, storePairKey } from './channel/sync';
import { UnknownSlideSlot } from './url/unknown-slide';
import { installProbe } from './probe/probe';
import { installReporter } from './embed/report';
import { initialTheme, applyTheme, toggleTheme } from './present/theme';
import { viewLink } from './url/study-route';
import { defaults } from './state/values';
import deckText from './text';
import { langWord } from './lang/lang';

/**
 * The runtime for a mode: an embed's one slide, or reveal.js with its stylesheet, a chunk of its own
 * fetched at once when the deck starts (every mode but the embed).
 */
function loadRuntime(mode: Mode): Promise<RuntimeClass> {
  if (mode === 'embed') return Promise.resolve(OneSlide);
  return import('./present/reveal-runtime').then((m) => m.default);
}

/** Start the lecture in the mode the URL asks for: wires the deck's controllers together. */
export async function startDeck(): Promise<void> {
  const mode = modeFromSearch(location.search);
  // reveal.js (not in an embed) is fetched at once, beside the first slide's demo.
  const runtime = loadRuntime(mode);
  const html = document.documentElement;
  html.dataset.mode = mode;
  applyTheme(initialTheme());
  installReporter(mode === 'embed', location.search);
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

  const loc: Location = new Location({
    replaceOnly: mode === 'embed',
    current: (): { id: string; query: string } | null =>
      current.id ? { id: current.id, query: current.query() } : null,
    onNavigate: (p) => navigate(p),
  });
  const first = loc.read();
  // An embed holds its one slide only.
  const deckSlides: readonly Slide<ParamSpec>[] =
    mode === 'embed' ? [allSlides.find((s) => s.id === first.id) ?? allSlides[0]!] : allSlides;
  const indexOf = (id: string | null): number => deckSlides.findIndex((s) => s.id === id);
  void deckSlides[indexOf(first.id)]?.load().catch(() => undefined);
  // Nothing on the page until the runtime is here: no slide shows unlaid-out meanwhile.
  const Runtime = await runtime.catch(() => loadRuntime(mode)); // a dropped chunk is asked for once more

  const host = document.getElementById('deck') ?? document.body;
  const { reveal, bodies } = buildSections(deckSlides);
  const speaker =
    mode === 'speaker' ? mountSpeakerView(host, reveal, !!pairKeyFromSearch(location.search)) : null;
  if (!speaker) host.append(reveal);
  const nav = mode === 'deck' ? reflowNav(host, deckSlides.length) : null;
  const announce = announcer(host);

  let shared: SharedRenderer | null = null;
  try {
    shared = sharedRenderer();
  } catch {
    shared = null;
  }

  // Only the speaker view and the window that opened it mirror each other: this window makes the
  // pair's key when S opens the speaker view and hands it over in its URL (sync.ts). An embed, a
  // print and a second tab have no key and join no channel.
  const pairKey =
    mode === 'speaker' ? pairKeyFromSearch(location.search) : mode === 'deck' ? storedPairKey() : null;
  // Reflowing (phones, narrow frames) or the scaled projector slide; re-decided on every resize.
  const layout = bindLayoutMode(mode, () => {
    current.mounted?.stage.invalidate();
    height?.update();
  });
  const openSpeaker = (): void => {
    const key = storedPairKey() ?? newPairKey();
    storePairKey(key);
    sync.pair(key);
    window.open(
      `${location.pathname}?speaker&pair=${key}${langWord(location.search) ? `&${langWord(location.search)}` : ''}${location.hash}`,
      'keyframing-speaker',
      'popup,width=1400,height=820',
    );
  };
  const deck = new Runtime(reveal, revealOptions(mode, openSpeaker, layout.current() === 'reflow'));
  layout.attach(deck);
  nav?.bind(deck);
  const resizeOrigin = mode === 'embed' ? parseResizeOrigin(location.search) : null;
  const height = resizeOrigin
    ? postEmbedHeight(resizeOrigin, {
        reflowing: () => layout.current() === 'reflow',
        margin: marginFor(mode),
      })
    : null;
  // A reflowed slide scrolls: the panels move on the page and the canvas behind them must follow.
  document.addEventListener('scroll', () => current.mounted?.stage.invalidate(), {
    capture: true,
    passive: true,
  });
  const stepOfDeck = (): number => {
    const f = deck.getIndices().f;
    return typeof f === 'number' ? f + 1 : 0;
  };
  /** Show reveal step `step` of the slide on screen (step 0: no fragment shown). */
  const deckStepTo = (step: number): void => {
    if (stepOfDeck() !== step) deck.navigateFragment(step - 1);
  };

  // Messages from the other window are applied without being echoed back (remote.ts).
  const remote = new RemoteWindow(pairKey, {
    slides: deckSlides,
    mounted: () => current.mounted,
    shownId: () => deckSlides[deck.getIndices().h]?.id,
    slideTo: (i) => deck.slide(i),
    step: stepOfDeck,
    stepTo: deckStepTo,
  });
  const { sync, clocks } = remote;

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
      if (source !== 'remote' && !remote.applying) sync.params(slide.id, values);
      if (committed) loc.schedule();
    },
  });
  const thumbnails = new OverviewPictures({
    slides: deckSlides,
    bodies,
    shared,
    current: () => current.mounted,
  });
  const nextPicture = speaker ? new NextSlidePicture(speaker, thumbnails, (id) => bodies.get(id)) : null;
  installProbe({
    shared,
    current: () => current.mounted,
    ids: () => deckSlides.map((s) => s.id),
    goTo: (id) => goTo(id),
    stepTo: deckStepTo,
  });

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

  /**
   * The address names no slide of the deck: say so on screen, with the nearest id as a link, and
   * in the live region (never a silent fallback). An embed holds one slide: following the link
   * replaces its address and loads that slide (the host page's history is left alone).
   */
  const notice = new UnknownSlideSlot(
    host,
    allSlides.map((s) => s.id),
    {
      relayout: () => {
        deck.layout();
        height?.update();
      },
      ...(mode === 'embed' ? { follow: (id: string) => location.replace(formatHash(id, '')) } : {}),
    },
  );
  /** The first slide has been shown: later slide changes are history entries. */
  let started = false;
  /** The notice waiting for the first slide's announcement, so that one message says both. */
  let noticeDue: string | null = null;

  /** Mount the slide reveal now shows, with the URL's state when the URL names it. */
  const onSlideChanged = (): void => {
    const i = deck.getIndices().h;
    const slide = deckSlides[i];
    if (!slide || current.id === slide.id) return;
    if (noticeDue === null) notice.clear();
    const here = loc.read();
    const initial = here.id === slide.id ? parseParams(slide.params, here.query) : defaults(slide.params);
    const push = started && here.id !== slide.id;
    // This window turned the slide (not the other's message): the other window, mounting it too,
    // takes its clocks from here, so autoplaying clocks start in lockstep.
    const lead = started && !remote.applying;
    shown = current.show(slide, initial).then((m) => {
      if (!m) return;
      clocks.watch(m);
      if (lead) clocks.sendAll(m);
      // A slide change is a history entry; a link's state is written back as it is shown
      // (canonical), and so is the first slide, whatever the address named: no entry of its own.
      loc.write(push);
      prefetch(i);
      if (deck.isOverview()) void thumbnails.show(); // the selection moved: the slide left becomes a thumbnail
      nextPicture?.follow(deckSlides[i + 1] ?? null); // the speaker view's picture of the next slide
      height?.update();
    });
    speaker?.show(slide, deckSlides[i + 1] ?? null);
    nav?.update();
    // The first slide is not posted: a window joining the pair asks for the other's (hello).
    if (!remote.applying && started) sync.slide(slide.id, stepOfDeck());
    const where = deckText.slideOf(i + 1, deckSlides.length, slide.title);
    // One message, urgent: a later "Slide 1 of 41" in the same frame must not replace the notice.
    if (noticeDue !== null) announce(`${noticeDue} ${where}`, true);
    else announce(where);
    noticeDue = null;
    started = true;
  };
  const onStepChanged = (): void => {
    nav?.update();
    height?.update();
    current.mounted?.setStep(stepOfDeck());
    // Posted even while the slide is still mounting (a quick → → on arrival): the other window
    // must end on this step too. The slide is reveal's, which the mount will read its step from.
    const id = deckSlides[deck.getIndices().h]?.id;
    if (id && started && !remote.applying) sync.slide(id, stepOfDeck());
  };
  /** Back, Forward or an edited hash: another slide, or the same slide in another state. */
  const navigate = (p: Place): void => {
    if (indexOf(p.id) < 0 && allSlides.some((s) => s.id === p.id)) {
      location.reload(); // an embed holds one slide: another one is a page of its own
      return;
    }
    if (indexOf(p.id) < 0 && p.asked !== '') {
      announce(notice.show(p.asked, false), true);
      return;
    }
    notice.clear(); // the address names a slide again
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
    fillHelp(mode, () => viewLink(location.href, 'study', current.id ?? allSlides[0]!.id, current.query())),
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
  bindDeckKeys({
    undo: () => current.mounted?.state.undo() ?? false,
    theme: () => {
      toggleTheme();
      const m = current.mounted;
      // Colours are read at mount: remount the slide in its current state (its clocks where they
      // were: still in lockstep with the other window), and draw thumbnails and the next slide anew.
      thumbnails.clear();
      const slide = deckSlides[indexOf(m?.slide.id ?? null)];
      if (!m || !slide) return;
      const restore = clocks.carry(m);
      shown = current.show(slide, m.state.values).then((again) => {
        if (!again) return;
        restore(again);
        clocks.watch(again);
        nextPicture?.redraw();
      });
    },
    clock: () => current.mounted?.stage.clocks[0],
    active: () => mode !== 'embed' || document.hasFocus(),
    announce,
    turn: (by) => (by > 0 ? deck.next() : deck.prev()),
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
      void printAll(deckSlides, bodies, shared, printWithNotes(location.search)).then(
        () => (html.dataset.printReady = '1'),
      );
      return;
    }
    const start = Math.max(0, indexOf(first.id));
    if (deck.getIndices().h !== start) deck.slide(start);
    // An address that names no slide: the deck shows its first slide, and says so. (An embed
    // without any id too: a course page's frame must name its slide.)
    if (indexOf(first.id) < 0 && (first.asked !== '' || mode === 'embed'))
      noticeDue = notice.show(first.asked, true);
    onSlideChanged();
    await shown;
    loc.bind();
    if (sync.paired) sync.hello();
    html.dataset.ready = '1';
  });
}

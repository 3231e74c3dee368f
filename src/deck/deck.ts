import Reveal from 'reveal.js';
import { sharedRenderer, type SharedRenderer } from '../scene/renderer';
import { firstDrawAt, takeFrameWork } from '../scene/stats';
import { embedSnippet, formatHash, parseHash } from '../slides/hash';
import { defaults, parseParams, serializeParams, type ParamSpec } from '../slides/params';
import { slides as allSlides } from '../slides/index';
import type { Slide } from '../slides/types';
import { slideToolbar } from './chrome';
import { keyBelongsToControl } from './keys';
import { modeFromSearch } from './mode';
import { Mounted } from './mount';
import { printAll } from './print';
import { buildSpeakerPanel, type SpeakerPanel } from './speaker';
import { Sync } from './sync';
import { initialTheme, applyTheme, toggleTheme } from './theme';

/** Start the lecture in the mode the URL asks for. */
export function startDeck(): void {
  const mode = modeFromSearch(location.search);
  const html = document.documentElement;
  html.dataset.mode = mode;
  applyTheme(initialTheme());
  const reducedMotion = window.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

  const first = parseHash(location.hash);
  let deckSlides: readonly Slide<ParamSpec>[] = allSlides;
  if (mode === 'embed') {
    const one = allSlides.find((s) => s.id === first.id) ?? allSlides[0]!;
    deckSlides = [one];
  }
  const indexOf = (id: string | null): number => Math.max(0, deckSlides.findIndex((s) => s.id === id));

  const host = document.getElementById('deck') ?? document.body;
  const reveal = document.createElement('div');
  reveal.className = 'reveal';
  const slidesEl = document.createElement('div');
  slidesEl.className = 'slides';
  reveal.append(slidesEl);
  const bodies = new Map<string, HTMLElement>();
  for (const s of deckSlides) {
    const section = document.createElement('section');
    section.dataset.slide = s.id;
    section.setAttribute('aria-label', s.title);
    const h = document.createElement('h2');
    h.textContent = s.title;
    const body = document.createElement('div');
    body.className = 'slide-body';
    section.append(h, body);
    for (let i = 0; i < (s.steps ?? 0); i++) {
      const f = document.createElement('span');
      f.className = 'fragment step-marker';
      f.setAttribute('aria-hidden', 'true');
      section.append(f);
    }
    slidesEl.append(section);
    bodies.set(s.id, body);
  }
  const announcer = document.createElement('div');
  announcer.className = 'sr-only';
  announcer.setAttribute('aria-live', 'polite');
  announcer.id = 'announcer';
  let speaker: SpeakerPanel | null = null;
  if (mode === 'speaker') {
    const wrap = document.createElement('div');
    wrap.className = 'speaker-layout';
    const stageBox = document.createElement('div');
    stageBox.className = 'speaker-current';
    stageBox.append(reveal);
    speaker = buildSpeakerPanel();
    wrap.append(stageBox, speaker.el);
    host.append(wrap, announcer);
  } else host.append(reveal, announcer);

  const announce = (text: string): void => {
    announcer.textContent = '';
    // A fresh text node each time, so the same words are spoken again.
    requestAnimationFrame(() => (announcer.textContent = text));
  };

  let shared: SharedRenderer | null = null;
  try {
    shared = sharedRenderer();
  } catch {
    shared = null;
  }

  // A read-only window for the browser tests and `npm run perf`: memory and draw counts.
  Object.defineProperty(window, '__deck', {
    value: Object.freeze({
      memory: () => ({ ...(shared?.renderer?.info.memory ?? { geometries: 0, textures: 0 }) }),
      render: () => ({ ...(shared?.renderer?.info.render ?? {}) }),
      slide: () => current?.slide.id ?? null,
      ids: () => deckSlides.map((s) => s.id),
      params: () => (current ? JSON.parse(JSON.stringify(current.state.values)) : null),
      spec: () => (current ? JSON.parse(JSON.stringify(current.slide.params)) : null),
      hasWebGL: () => !!shared?.renderer,
      frameWork: () => takeFrameWork(),
      firstDrawAt: () => firstDrawAt(),
      play: () => current?.stage.clocks[0]?.play(),
      playing: () => current?.stage.clocks.some((c) => c.playing) ?? false,
      pause: () => current?.stage.clocks.forEach((c) => c.pause()),
      goTo: (id: string) => goTo(id),
    }),
  });

  const portrait = (): boolean => window.innerHeight > window.innerWidth * 1.15;
  const size = (): { width: number; height: number } =>
    portrait() ? { width: 1080, height: 1920 } : { width: 1920, height: 1080 };
  html.classList.toggle('portrait', portrait());

  const deck = new Reveal(reveal, {
    ...size(),
    margin: mode === 'embed' ? 0.02 : 0.04,
    minScale: 0.05,
    maxScale: 4,
    hash: false,
    history: false,
    respondToHashChanges: false,
    controls: mode !== 'embed',
    // Not the bouncing "next" arrow: its CSS animation runs for 100 s after every load until the
    // first navigation by key or arrow, and restyles the page in every frame of every slide
    // (the drag and play measurements of `npm run perf` each carried a style recalc per frame).
    controlsTutorial: false,
    progress: mode !== 'embed',
    slideNumber: mode === 'deck' ? 'c/t' : false,
    center: false,
    transition: 'none',
    backgroundTransition: 'none',
    embedded: mode === 'embed' || mode === 'speaker',
    postMessage: false,
    postMessageEvents: false,
    help: true,
    overview: mode !== 'embed',
    touch: true,
    view: mode === 'print' ? 'print' : null,
    // Not reveal's scroll view on phones: a portrait phone gets a 1080x1920 slide with stacked panels.
    scrollActivationWidth: 0,
    pdfSeparateFragments: false,
    keyboardCondition: (e: KeyboardEvent) => {
      if (keyBelongsToControl(e)) return false;
      // Embedded: keys only while the frame has focus (a page scrolled past must not turn it).
      return mode !== 'embed' || document.hasFocus();
    },
    keyboard: mode === 'deck' ? { 83: () => openSpeaker() } : { 83: () => undefined }, // S: our speaker view
    plugins: [],
  });

  const sync = new Sync((m) => {
    if (m.type === 'slide') {
      if (m.id !== current?.slide.id) goTo(m.id, true);
      deckStepTo(m.step);
    } else if (m.type === 'params' && m.id === current?.slide.id) {
      current.state.replace(m.values, 'remote');
    } else if (m.type === 'hello' && current) {
      sync.slide(current.slide.id, current.stageStep());
      sync.params(current.slide.id, current.state.values);
    }
  });

  let current: (Mounted & { stageStep(): number }) | null = null;
  let applyingRemote = false;
  let urlTimer = 0;
  let urlDue = 0;

  const queryOf = (m: Mounted): string => serializeParams(m.slide.params, m.state.values);
  const base = (): string => location.href.split('#')[0]!.replace(/[?&](embed|speaker)\b[^&#]*/g, '').replace(/\?$/, '');
  const writeUrl = (push: boolean): void => {
    if (!current || mode === 'print') return;
    const h = formatHash(current.slide.id, queryOf(current));
    if (h === location.hash) return;
    try {
      if (push) history.pushState(null, '', h);
      else history.replaceState(null, '', h);
    } catch {
      /* some sandboxes refuse history writes; the deck still works */
    }
  };
  // The permalink is rewritten at most once a second while a student drags and types.
  const scheduleUrl = (): void => {
    const now = performance.now();
    if (urlTimer) return;
    const wait = Math.max(0, 1000 - (now - urlDue));
    urlTimer = window.setTimeout(() => {
      urlTimer = 0;
      urlDue = performance.now();
      writeUrl(false);
    }, wait);
  };

  const mountAt = (index: number, initial: unknown): void => {
    current?.dispose();
    current = null;
    const slide = deckSlides[index];
    if (!slide) return;
    const body = bodies.get(slide.id)!;
    const m = new Mounted(slide, body, {
      shared,
      initial,
      print: false,
      embed: mode === 'embed',
      reducedMotion,
      step: stepOfDeck(),
      href: (id) => formatHash(id, ''),
      announce,
      onChange: (values, source, committed) => {
        if (source !== 'remote' && !applyingRemote) sync.params(slide.id, values);
        if (committed) scheduleUrl();
      },
    }) as Mounted & { stageStep(): number };
    m.stageStep = () => stepOfDeck();
    body.append(
      slideToolbar(mode === 'embed', {
        reset: () => m.state.reset(),
        link: () => base() + formatHash(slide.id, queryOf(m)),
        embedCode: () => embedSnippet(base(), slide.id, queryOf(m), slide.title),
        fullLecture: () => base() + formatHash(slide.id, queryOf(m)),
      }),
    );
    current = m;
    speaker?.show(slide, deckSlides[index + 1] ?? null);
    html.dataset.slide = slide.id;
  };

  const stepOfDeck = (): number => {
    const f = deck.getIndices().f;
    return typeof f === 'number' ? f + 1 : 0;
  };
  const deckStepTo = (step: number): void => {
    const h = deck.getIndices().h;
    if (stepOfDeck() !== step) deck.slide(h, 0, step - 1);
  };

  const goTo = (id: string | null, remote = false): void => {
    const i = indexOf(id);
    applyingRemote = remote;
    deck.slide(i);
    applyingRemote = false;
  };

  const onSlideChanged = (): void => {
    const i = deck.getIndices().h;
    const slide = deckSlides[i];
    if (!slide) return;
    if (current?.slide.id === slide.id) return;
    const hash = parseHash(location.hash);
    const initial = hash.id === slide.id ? parseParams(slide.params, hash.query) : defaults(slide.params);
    mountAt(i, initial);
    if (hash.id !== slide.id) writeUrl(true);
    if (!applyingRemote) sync.slide(slide.id, stepOfDeck());
    announce(`Slide ${i + 1} of ${deckSlides.length}: ${slide.title}`);
  };

  const onStepChanged = (): void => {
    if (!current) return;
    current.setStep(stepOfDeck());
    if (!applyingRemote) sync.slide(current.slide.id, stepOfDeck());
  };

  function openSpeaker(): void {
    const url = `${location.pathname}?speaker${location.hash}`;
    window.open(url, 'keyframing-speaker', 'popup,width=1400,height=820');
  }

  deck.on('slidechanged', onSlideChanged);
  deck.on('fragmentshown', onStepChanged);
  deck.on('fragmenthidden', onStepChanged);
  deck.on('resize', () => current?.stage.invalidate());
  deck.on('overviewshown', () => html.classList.add('overview'));
  deck.on('overviewhidden', () => {
    html.classList.remove('overview');
    current?.stage.invalidate();
  });

  window.addEventListener('popstate', () => {
    const h = parseHash(location.hash);
    if (h.id && h.id !== current?.slide.id) goTo(h.id);
    else if (current && h.id === current.slide.id) current.state.replace(parseParams(current.slide.params, h.query), 'url');
  });
  window.addEventListener('hashchange', () => {
    const h = parseHash(location.hash);
    if (h.id && h.id !== current?.slide.id) goTo(h.id);
  });
  window.addEventListener('resize', () => {
    const p = portrait();
    if (p !== html.classList.contains('portrait')) {
      html.classList.toggle('portrait', p);
      deck.configure(size());
    }
  });

  document.addEventListener('keydown', (e) => {
    if (keyBelongsToControl(e) && !(e.key === 'z' && (e.ctrlKey || e.metaKey))) return;
    if ((e.ctrlKey || e.metaKey) && !e.shiftKey && e.key.toLowerCase() === 'z') {
      if (current?.state.undo()) {
        e.preventDefault();
        announce('Undone');
      }
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    if (mode === 'embed' && !document.hasFocus()) return;
    const clock = current?.stage.clocks[0];
    const k = e.key.toLowerCase();
    if (k === 'd') {
      toggleTheme();
      if (current) {
        const values = current.state.values;
        const i = deck.getIndices().h;
        mountAt(i, values);
      }
    } else if (clock && k === 'k') clock.toggle();
    else if (clock && k === 'j') clock.step(-1 / 30);
    else if (clock && k === 'l') clock.step(1 / 30);
    else return;
    e.preventDefault();
    e.stopPropagation();
  }, true);

  void deck.initialize().then(() => {
    // Reveal reads out each slide's whole text in its own live region; ours says it once, briefly.
    const status = reveal.querySelector('.aria-status');
    status?.setAttribute('aria-live', 'off');
    status?.setAttribute('aria-hidden', 'true');
    for (const [code, key, description] of [
      [75, 'K', 'Play / pause the demo'],
      [74, 'J', 'Step the demo back'],
      [76, 'L', 'Step the demo forward'],
      [68, 'D', 'Dark / light theme'],
      [90, 'Ctrl+Z', 'Undo the last change'],
    ] as const) {
      // Listed in reveal's help (?); the handler above acts first. This also takes J, K, L away
      // from reveal's vi-style navigation: here they drive the clock.
      deck.addKeyBinding({ keyCode: code, key, description }, () => undefined);
    }
    if (mode === 'print') {
      void printAll(deckSlides, bodies, shared).then(() => (html.dataset.printReady = '1'));
      return;
    }
    const start = indexOf(first.id);
    if (first.id && first.id !== deckSlides[start]?.id && mode !== 'embed') {
      announce(`There is no slide called “${first.id}”; showing the first slide.`);
    }
    if (deck.getIndices().h !== start) deck.slide(start);
    onSlideChanged();
    if (mode === 'speaker') sync.hello();
    html.dataset.ready = '1';
  });
}

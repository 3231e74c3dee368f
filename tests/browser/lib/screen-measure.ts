/**
 * What a reader of one slide gets on this screen, measured in the page in one call (it is passed to
 * `page.evaluate`, so it is self-contained): the smallest text as rendered (font size × CSS zoom ×
 * reveal's scale), interactive boxes that cover other content, controls that cannot be scrolled to
 * or that another element covers at their centre (`elementFromPoint`), touch targets under 44x44,
 * and the colours each panel draws (1: blank). Every problem is a line naming the slide, the element
 * and the size, so a failing sweep says what to fix.
 */
export interface MeasureOptions {
  /** The label of the screen (`390x844`), put in every problem. */
  size: string;
  /** Touch screen: every target at least 44x44 CSS px. */
  touch: boolean;
}

export interface SlideMeasure {
  id: string;
  layout: 'reflow' | 'projector';
  /** Smallest body text (px as rendered, or slide px on the projector) and where. */
  minBody: { px: number; where: string };
  /** Smallest other text: tick labels, legends, readouts, buttons, captions, formulas. */
  minSmall: { px: number; where: string };
  problems: string[];
  colours: number[];
  controls: number;
  /** ms since the start at the end of each phase (text, overlaps, controls, pixels). */
  times?: number[];
}

export async function measureSlide(o: MeasureOptions): Promise<SlideMeasure> {
  const html = document.documentElement;
  const reflow = html.classList.contains('layout-reflow');
  const section = document.querySelector<HTMLElement>('.reveal .slides > section.present');
  const id = section?.dataset.slide ?? '?';
  const problems: string[] = [];
  const at = `${o.size} ${id}`;
  if (!section)
    return {
      id,
      layout: reflow ? 'reflow' : 'projector',
      minBody: { px: 0, where: '' },
      minSmall: { px: 0, where: '' },
      problems: [`${at}: no slide shown`],
      colours: [],
      controls: 0,
    };

  // reveal.js makes a slide holding a <section> a vertical stack on its next sync: pointer events off
  if (section.querySelector('section') || section.classList.contains('stack'))
    problems.push(`${at}: the slide holds a <section>: reveal.js makes it a stack and its controls dead`);

  // The formulas are typeset when KaTeX has arrived; the fonts must be in for sizes to be final.
  await document.fonts.ready;
  // KaTeX arrives once and typesets every waiting formula together (one may stay empty on purpose).
  for (let i = 0; i < 60 && section.querySelector('.formula:empty') && !section.querySelector('.katex'); i++)
    await new Promise((r) => setTimeout(r, 50));

  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));

  const tStart = performance.now();
  const times: number[] = [];
  const lap = (): void => void times.push(Math.round(performance.now() - tStart));
  const slides = document.querySelector<HTMLElement>('.reveal .slides')!;
  const t = getComputedStyle(slides).transform;
  const scale = reflow || t === 'none' ? 1 : new DOMMatrix(t).a;
  const describe = (el: Element, text = ''): string => {
    const cls =
      typeof el.className === 'string' && el.className
        ? '.' + el.className.trim().split(/\s+/).join('.')
        : '';
    const label = (text || el.getAttribute('aria-label') || el.textContent || '')
      .trim()
      .replace(/\s+/g, ' ')
      .slice(0, 40);
    return `<${el.tagName.toLowerCase()}${cls}> "${label}"`;
  };
  /** Clipped to nothing (the title slide's heading, kept for screen readers). */
  const clips = new Map<Element, boolean>();
  const clipped = (el: Element | null): boolean => {
    if (!el || el === section.parentElement) return false;
    let c = clips.get(el);
    if (c === undefined) {
      const cs = getComputedStyle(el);
      c = (cs.clip !== 'auto' && cs.clip !== '' && cs.position === 'absolute') || clipped(el.parentElement);
      clips.set(el, c);
    }
    return c;
  };
  const visible = (el: Element): boolean =>
    el.checkVisibility({ visibilityProperty: true, opacityProperty: true } as CheckVisibilityOptions) &&
    !el.closest('.sr-only, [aria-hidden="true"], .katex-mathml') &&
    !clipped(el);

  // ---- text sizes
  const roots: Element[] = [section];
  const nav = document.querySelector('.reflow-nav');
  if (nav && visible(nav)) roots.push(nav);
  const minBody = { px: Infinity, where: '' };
  const minSmall = { px: Infinity, where: '' };
  const textBoxes: { el: Element; rect: DOMRect }[] = [];
  for (const root of roots) {
    const walk = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let n = walk.nextNode(); n; n = walk.nextNode()) {
      const text = n.textContent ?? '';
      if (!text.trim()) continue;
      const el = n.parentElement!;
      if (!visible(el)) continue;
      const range = document.createRange();
      range.selectNodeContents(n);
      const rects = [...range.getClientRects()].filter((r) => r.width > 0.5 && r.height > 0.5);
      if (!rects.length) continue;
      for (const rect of rects) textBoxes.push({ el, rect });
      const zoom = (el as HTMLElement & { currentCSSZoom?: number }).currentCSSZoom ?? 1;
      const px = parseFloat(getComputedStyle(el).fontSize) * zoom * (reflow ? scale : 1);
      // KaTeX's sub- and superscripts are 0.7 of their formula by typographic rule; on the projector
      // they are left out (the named inner fractions are not: they must be full size).
      if (!reflow && el.closest('.msupsub')) continue;
      const body =
        !!el.closest('p, li') &&
        !el.closest(
          '.katex, .readout-line, .readout-value, .readout, .control, .legend, .slide-toolbar, .panel-view, figcaption',
        );
      const m = body ? minBody : minSmall;
      if (px < m.px) {
        m.px = px;
        m.where = describe(el, text);
      }
    }
  }
  const bodyMin = reflow ? 16 : 24;
  const smallMin = reflow ? 14 : 24;
  const unit = reflow ? 'px' : 'slide px';
  if (minBody.px < bodyMin - 0.05)
    problems.push(`${at}: body text ${minBody.where} at ${minBody.px.toFixed(1)} ${unit} < ${bodyMin}`);
  if (minSmall.px < smallMin - 0.05)
    problems.push(`${at}: text ${minSmall.where} at ${minSmall.px.toFixed(1)} ${unit} < ${smallMin}`);
  // A table reads across: reflowed, it fits the column (fewer digits, narrower cells, stacked rows), never scrolls sideways.
  if (reflow)
    for (const t of section.querySelectorAll('table'))
      if (t.scrollWidth > t.clientWidth + 1)
        problems.push(
          `${at}: ${describe(t)} scrolls sideways (${t.scrollWidth} > ${t.clientWidth} layout px)`,
        );

  lap();
  // ---- interactive boxes
  const interactive = [
    ...section.querySelectorAll<HTMLElement>(
      'button, input, select, textarea, a[href], [role="slider"], [role="button"], .handle, [tabindex]:not([tabindex="-1"])',
    ),
    ...(roots.length > 1 ? [...roots[1]!.querySelectorAll<HTMLElement>('button')] : []),
  ].filter((el) => !el.classList.contains('panel-view') && visible(el));
  const panelOf = (el: Element): Element | null => el.closest('.panel-view');
  /** The box that scrolls `el`, or null: boxes of two scrollers never lie over each other's content. */
  const scrollerOf = (el: Element): Element | null => {
    for (let p = el.parentElement; p; p = p.parentElement) {
      const cs = getComputedStyle(p);
      if (/(auto|scroll)/.test(cs.overflowY + cs.overflowX)) return p;
    }
    return null;
  };
  const labelOf = (el: HTMLElement): Element | null =>
    el.closest('label') ?? (el.id ? section.querySelector(`label[for="${CSS.escape(el.id)}"]`) : null);
  const overlaps = (a: DOMRect, b: DOMRect): boolean =>
    Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 &&
    Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
  const vw = window.innerWidth;
  const vh = window.innerHeight;

  /** Scroll what may scroll so `el` is in view (the column, a side column); no hidden overflow is moved. */
  const bringIntoView = (el: HTMLElement): void => {
    for (let p = el.parentElement; p; p = p.parentElement) {
      const cs = getComputedStyle(p);
      if (!/(auto|scroll)/.test(cs.overflowY + cs.overflowX)) continue;
      const pr = p.getBoundingClientRect();
      const er = el.getBoundingClientRect();
      if (p.scrollHeight > p.clientHeight + 1)
        p.scrollTop += er.top + er.height / 2 - (pr.top + Math.min(pr.height, vh) / 2);
      if (p.scrollWidth > p.clientWidth + 1 && /(auto|scroll)/.test(cs.overflowX))
        p.scrollLeft += er.left + er.width / 2 - (pr.left + pr.width / 2);
    }
  };

  // Overlaps first, where the page is now: within one scroller the boxes keep their places.
  const scrollers = new Map<Element, Element | null>();
  const sc = (el: Element): Element | null => {
    if (!scrollers.has(el)) scrollers.set(el, scrollerOf(el));
    return scrollers.get(el)!;
  };
  for (const a of interactive) {
    const ra = a.getBoundingClientRect();
    const name = describe(a);
    const label = labelOf(a);
    const pa = panelOf(a);
    for (const b of interactive) {
      if (b === a || a.contains(b) || b.contains(a) || sc(a) !== sc(b)) continue;
      if (pa && pa === panelOf(b)) continue;
      if (a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_PRECEDING) continue; // each pair once
      if (overlaps(ra, b.getBoundingClientRect())) problems.push(`${at}: ${name} overlaps ${describe(b)}`);
    }
    for (const tb of textBoxes) {
      if (a.contains(tb.el) || (label && label.contains(tb.el)) || sc(a) !== sc(tb.el)) continue;
      if (pa && pa === panelOf(tb.el)) continue;
      const fs = tb.el.closest('fieldset');
      if (fs && fs.contains(a) && tb.el.closest('legend')) continue;
      if (overlaps(ra, tb.rect)) {
        problems.push(`${at}: ${name} overlaps text ${describe(tb.el)}`);
        break;
      }
    }
    if (!pa) {
      for (const v of section.querySelectorAll('.panel-view')) {
        if (v.contains(a) || !visible(v) || sc(a) !== sc(v)) continue;
        if (overlaps(ra, v.getBoundingClientRect()))
          problems.push(`${at}: ${name} overlaps the panel ${describe(v)}`);
      }
    }
  }

  lap();
  // Then each control in turn, scrolled to: reachable, on top at its centre, big enough to touch.
  for (const a of interactive) {
    bringIntoView(a);
    const ra = a.getBoundingClientRect();
    const name = describe(a);
    const label = labelOf(a);
    const cx = ra.left + ra.width / 2;
    const cy = ra.top + ra.height / 2;
    if (cx < 0 || cy < 0 || cx > vw || cy > vh) {
      problems.push(
        `${at}: ${name} cannot be scrolled into view (centre ${cx.toFixed(0)},${cy.toFixed(0)} in ${vw}x${vh})`,
      );
      continue;
    }
    const hit = document.elementFromPoint(cx, cy);
    // A scrub (kit/scrub.ts: the moving object, a plot's cursor) lies under its panel's handles by
    // design, and moves with the clock: caught passing a key, the key is on top for that moment.
    const passing =
      a.classList.contains('scrub') && !!hit?.closest('.handle') && panelOf(hit!) === panelOf(a);
    if (!passing && (!hit || !(a.contains(hit) || (label && label.contains(hit) && a.tagName === 'INPUT')))) {
      problems.push(`${at}: ${name} is covered at its centre by ${hit ? describe(hit) : 'nothing'}`);
    }
    if (o.touch) {
      let w = ra.width;
      let h = ra.height;
      if (a.matches('input[type="checkbox"], input[type="radio"]') && label) {
        const rl = label.getBoundingClientRect();
        w = Math.max(w, rl.width);
        h = Math.max(h, rl.height);
      }
      if (a.classList.contains('handle')) {
        const after = getComputedStyle(a, '::after');
        const zoom = (a as HTMLElement & { currentCSSZoom?: number }).currentCSSZoom ?? 1;
        w = Math.max(w, parseFloat(after.width) * zoom * scale || 0);
        h = Math.max(h, parseFloat(after.height) * zoom * scale || 0);
      }
      if (w < 43.5 || h < 43.5)
        problems.push(`${at}: touch target ${name} is ${w.toFixed(0)}x${h.toFixed(0)} < 44x44`);
    }
  }

  lap();
  // ---- the demo draws
  const deck = (window as unknown as { __deck: { panelColours(): number[]; hasWebGL(): boolean } }).__deck;
  // Only panels on screen are drawn: each is scrolled to before its pixels are read. The controls
  // above scrolled the column; the stage reads the panels' boxes once a frame, so one passes first
  // (a panel that ended up in view would otherwise be read where the stage last saw it).
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  let colours: number[] = [];
  let readInView = false;
  for (const v of section.querySelectorAll<HTMLElement>('.panel-view')) {
    const r = v.getBoundingClientRect();
    const inView = r.top >= 0 && r.bottom <= vh && r.left >= 0 && r.right <= vw;
    if (inView && readInView) continue; // drawn with the others, read already
    if (!inView) {
      bringIntoView(v);
      // The stage reads the boxes once a frame: the scroll is seen from the next one.
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    }
    readInView ||= inView;
    const now = deck.panelColours();
    colours = now.map((c, i) => Math.max(c, colours[i] ?? 0));
  }
  lap();
  colours.forEach((c, i) => {
    if (c < 2) problems.push(`${at}: panel ${i + 1} is blank (${c} colour)`);
  });
  return {
    id,
    layout: reflow ? 'reflow' : 'projector',
    minBody,
    minSmall,
    problems,
    colours,
    controls: interactive.length,
    times,
  };
}

import { Dots } from '../../scene/marks/dots';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { EXERCISES } from '../kit/exercise/catalogue';
import { choices, slider } from '../kit/controls';
import { readProgress, type Progress } from '../kit/exercise/progress';
import { el, para, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

/** What one exercise's line says of the session so far. */
export function standing(p: Progress | undefined): string {
  if (!p || (p.attempts === 0 && !p.shown)) return txt.notTried;
  if (p.correct) return txt.solved(p.attempts);
  return p.shown ? txt.shown(p.attempts) : txt.notSolved(p.attempts);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  para(side, txt.intro);
  choices(side, ctx, 'show', txt.show, txt.shows);
  const summary = para(side, '', 'exercises-summary');
  slider(side, ctx, 'at', {
    label: txt.exercise,
    format: (i) => txt.exerciseValue(i, EXERCISES[i - 1]?.title ?? ''),
  });
  const pointed = para(side, '', 'exercises-pointed');
  const list = el('ol', 'exercises-list', main);

  const panel = ctx.stage.panel(side, {
    bounds: { x: [-0.5, EXERCISES.length - 0.5], y: [-1, 1] },
    aspect: 'stretch',
    caption: txt.caption,
  });
  panel.el.classList.add('exercises-track');
  const line = new Polyline({ capacity: 2, width: 4, color: surface().faint });
  line.setPoints([-0.5, 0, 0, EXERCISES.length - 0.5, 0, 0], 2);
  const open = new Dots({ capacity: EXERCISES.length, size: 22, ring: 4, color: color('key') });
  const done = new Dots({ capacity: EXERCISES.length, size: 22, color: color('key') });
  const ring = new Dots({ capacity: 1, size: 40, ring: 5, color: color('accent') });
  panel.add(line, open, done, ring);

  const progress = readProgress();
  let lastAt = ctx.params.at;
  const update = (): void => {
    list.replaceChildren();
    const xyOpen: number[] = [];
    const xyDone: number[] = [];
    let solved = 0;
    EXERCISES.forEach((e, i) => {
      const p = progress[e.id];
      const ok = !!p?.correct;
      if (ok) solved++;
      (ok ? xyDone : xyOpen).push(i, 0, 0);
      if ((ctx.params.show === 'open' && ok) || (ctx.params.show === 'solved' && !ok)) return;
      const li = el('li', 'exercises-item', list);
      li.dataset.exercise = e.id;
      li.value = i + 1;
      if (i === ctx.params.at - 1) li.setAttribute('aria-current', 'true');
      const a = el('a', '', li, e.title);
      a.href = ctx.href(e.slide);
      el('span', 'exercises-standing', li, ` · ${standing(p)}`);
      el('p', 'exercises-task', li, e.task);
    });
    if (!list.children.length)
      el('li', 'exercises-empty', list, ctx.params.show === 'solved' ? txt.noneSolved : txt.allSolved);
    // the item pointed at scrolls into the list's view when the slider moves (the list is its offset parent)
    const current = list.querySelector<HTMLElement>('[aria-current="true"]');
    if (current && ctx.params.at !== lastAt)
      list.scrollTop = current.offsetTop - (list.clientHeight - current.offsetHeight) / 2;
    lastAt = ctx.params.at;
    const at = EXERCISES[ctx.params.at - 1]!;
    ring.setPoints([ctx.params.at - 1, 0, 0], 1);
    pointed.textContent = txt.hintFor(at.title, at.hint);
    open.setPoints(xyOpen, xyOpen.length / 3);
    done.setPoints(xyDone, xyDone.length / 3);
    const text = txt.summary(solved, EXERCISES.length);
    summary.textContent = text;
    panel.describe(txt.describe(EXERCISES.length, solved, ctx.params.at));
    panel.invalidate();
  };
  ctx.onParams(update);
  update();
}

import { Dots } from '../../../scene/marks/dots';
import type { Panel } from '../../../scene/panel/panel';
import { color } from '../../../scene/theme';
import { exerciseInfo } from './catalogue';
import { RESULT_EVENT, type ExerciseLogic, type ResultDetail, type Verdict } from './types';
import type { SlideContext } from '../../types';
import { choices } from '../controls';
import { recordProgress } from './progress';
import { el } from '../layout';
import type { IntField, KeysOfKind, ParamSpec, ParamValues } from '../schema';
import './panel.css';
import kitText from '../text';

export interface ExerciseOptions<S extends ParamSpec> {
  /** Where the exercise's marks (a target) are drawn. */
  panel?: Panel;
  /** A typed answer bound to a number param (e.g. a u read off a table). */
  answer?: { key: KeysOfKind<S, 'number'>; label: string };
  /** An answer chosen from options bound to an enum param ('' = not answered, not offered). */
  choose?: { key: KeysOfKind<S, 'enum'>; legend: string; labels: Record<string, string> };
}

/** How long "Show solution" takes to move the state to the solution (instant under reduced motion). */
const SOLVE_MS = 700;

/**
 * An exercise that checks itself (the catalogue's `logic.id`): the task, Check (counts the attempt
 * in `tries`, which is in the permalink, and says right or wrong and why), a hint after a wrong try,
 * and Show solution, which animates the slide's own state to one that passes. All native buttons and
 * inputs: keyboard-operable. Closed to one line in the deck until opened (open in an embed, in print
 * and once tried).
 */
export function exercise<S extends ParamSpec & { tries: IntField }>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  logic: ExerciseLogic<ParamValues<S>>,
  opts: ExerciseOptions<S> = {},
): { box: HTMLDetailsElement; check(): Verdict } {
  const info = exerciseInfo(logic.id);
  const tries = (): number => ctx.params.tries as number;
  const box = el('details', 'exercise', parent);
  box.dataset.exercise = info.id;
  box.open = ctx.embed || ctx.print || tries() > 0;
  const summary = el('summary', 'exercise-title', box, kitText.exercise.title(info.title));
  // In one column (a narrow embed, a phone, the study view) the exercise is at the end of the side
  // column, screens below the pictures: a button at the top of the slide goes there and opens it.
  // Shown only in the reflowing layout (exercise.css); the projector slide has it in view.
  if (!ctx.print) {
    const jump = document.createElement('button');
    jump.type = 'button';
    jump.className = 'control-button exercise-jump';
    jump.textContent = kitText.exercise.jump(info.title);
    ctx.root.prepend(jump);
    jump.addEventListener('click', () => {
      box.open = true;
      box.scrollIntoView({ block: 'start', behavior: ctx.reducedMotion ? 'auto' : 'smooth' });
      summary.focus({ preventScroll: true });
    });
  }
  el('p', 'exercise-task', box, info.task);
  if (opts.answer) {
    const wrap = el('label', 'control exercise-answer', box);
    el('span', '', wrap, opts.answer.label);
    const input = el('input', '', wrap);
    const field = ctx.spec[opts.answer.key] as { min: number; max: number; step?: number };
    input.type = 'number';
    input.inputMode = 'decimal';
    Object.assign(input, {
      min: String(field.min),
      max: String(field.max),
      step: String(field.step ?? 'any'),
    });
    const key = opts.answer.key;
    // a typed value is clamped and quantised by the deck like any other; the field then shows it
    input.addEventListener('change', () => {
      const v = input.valueAsNumber;
      if (Number.isFinite(v)) ctx.set({ [key]: v } as Partial<ParamValues<S>>, { commit: true });
      else input.value = String(ctx.params[key]);
    });
    const show = (): void => {
      const v = ctx.params[key] as number;
      if (document.activeElement !== input || input.valueAsNumber !== v) input.value = String(v);
    };
    ctx.onParams(show);
    show();
  }
  if (opts.choose) {
    const fs = choices(box, ctx, opts.choose.key, opts.choose.legend, opts.choose.labels);
    fs.querySelector<HTMLInputElement>('input[value=""]')?.closest('label')?.remove();
  }
  const buttons = el('div', 'button-row', box);
  const checkBtn = el('button', 'control-button exercise-check', buttons, kitText.exercise.check);
  const solveBtn = el('button', 'control-button exercise-solve', buttons, kitText.exercise.solve);
  checkBtn.type = solveBtn.type = 'button';
  const out = el('p', 'exercise-verdict', box);
  out.setAttribute('role', 'status');
  const hint = el('p', 'exercise-hint', box, kitText.exercise.hint(info.hint));
  const count = el('p', 'exercise-tries', box);

  // The verdict belongs to the state it judged: a change of the state (not of `tries`) hides it.
  const stateKey = (p: ParamValues<S>): string => JSON.stringify({ ...p, tries: 0 });
  let judged: string | null = null;
  let lastRight = false;
  const say = (v: Verdict, prefix: string): void => {
    out.textContent = `${prefix} ${v.why}`;
    out.dataset.correct = String(v.correct);
    out.hidden = false;
    judged = stateKey(ctx.params);
    lastRight = v.correct;
  };
  const refresh = (): void => {
    if (judged !== null && judged !== stateKey(ctx.params)) {
      judged = null;
      out.hidden = true;
    }
    if (judged === null) out.hidden = true;
    hint.hidden = !(tries() > 0 && !(judged !== null && lastRight));
    const n = tries();
    count.textContent = n === 0 ? '' : kitText.exercise.checked(n);
  };

  const marks =
    logic.marks && opts.panel ? new Dots({ capacity: 4, size: 30, ring: 5, color: color('accent') }) : null;
  if (marks) opts.panel!.add(marks);
  const drawMarks = (): void => {
    if (!marks) return;
    const m = logic.marks!(ctx.params);
    marks.setPoints(
      m.flatMap((q) => [q[0]!, q[1]!, 0]),
      m.length,
    );
    opts.panel!.invalidate();
  };

  const check = (): Verdict => {
    stop();
    const attempts = Math.min(999, tries() + 1);
    ctx.set({ tries: attempts } as Partial<ParamValues<S>>, { commit: true });
    const v = logic.check(ctx.params);
    say(v, v.correct ? kitText.exercise.right : kitText.exercise.notYet);
    recordProgress(info.id, { attempts, correct: v.correct });
    const detail: ResultDetail = { exercise: info.id, correct: v.correct, attempts };
    ctx.root.dispatchEvent(new CustomEvent(RESULT_EVENT, { bubbles: true, detail }));
    refresh();
    return v;
  };

  // Show solution: numbers and point lists glide to the solution; other values switch at the end.
  let frame = 0;
  const stop = (): void => {
    if (frame) cancelAnimationFrame(frame);
    frame = 0;
  };
  const finish = (target: Partial<ParamValues<S>>): void => {
    frame = 0;
    ctx.set(target, { commit: true });
    say(logic.check(ctx.params), kitText.exercise.solution);
    recordProgress(info.id, { shown: true });
    refresh();
  };
  const solve = (): void => {
    stop();
    const from = ctx.params;
    const target = logic.solution(from);
    if (ctx.reducedMotion || ctx.print) return finish(target);
    const t0 = performance.now();
    const tick = (now: number): void => {
      const k = Math.min(1, (now - t0) / SOLVE_MS);
      if (k >= 1) return finish(target);
      const e = k * k * (3 - 2 * k);
      const patch: Record<string, unknown> = {};
      for (const [key, to] of Object.entries(target)) {
        const a = (from as Record<string, unknown>)[key];
        if (typeof a === 'number' && typeof to === 'number' && ctx.spec[key]?.kind === 'number')
          patch[key] = a + (to - a) * e;
        else if (Array.isArray(a) && Array.isArray(to) && a.length === to.length)
          patch[key] = (to as number[][]).map((q, i) => q.map((x, d) => a[i][d] + (x - a[i][d]) * e));
      }
      ctx.set(patch as Partial<ParamValues<S>>);
      frame = requestAnimationFrame(tick);
    };
    frame = requestAnimationFrame(tick);
  };

  checkBtn.addEventListener('click', () => void check());
  solveBtn.addEventListener('click', solve);
  if (ctx.print) buttons.hidden = true;
  ctx.onParams(() => {
    refresh();
    drawMarks();
  });
  refresh();
  drawMarks();
  return { box, check };
}

import type { KeysOfKind, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';
import { el } from './layout';
import './controls.css';

type NumberKeys<S extends ParamSpec> = KeysOfKind<S, 'number' | 'int'>;

let uid = 0;
const nextId = (p: string): string => `${p}-${++uid}`;

/**
 * A range slider bound to a number param: it writes the param as it moves (committing on
 * release) and follows the param when it changes elsewhere (Reset, Undo, the other window).
 */
export function slider<S extends ParamSpec>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  key: NumberKeys<S>,
  opts: { label: string; format?: (v: number) => string; step?: number },
): HTMLInputElement {
  const field = ctx.spec[key] as { kind: 'number' | 'int'; min: number; max: number; step?: number };
  const wrap = el('div', 'control control-slider', parent);
  const id = nextId('s');
  const lab = el('label', '', wrap, opts.label);
  lab.htmlFor = id;
  const input = el('input', '', wrap);
  input.type = 'range';
  input.id = id;
  input.min = String(field.min);
  input.max = String(field.max);
  input.step = String(
    opts.step ?? (field.kind === 'int' ? 1 : (field.step ?? (field.max - field.min) / 200)),
  );
  const out = el('output', 'control-value', wrap);
  out.htmlFor.add(id);
  const fmt = opts.format ?? ((v: number) => (field.kind === 'int' ? String(v) : v.toFixed(2)));
  const show = (p: ParamValues<S>): void => {
    const v = p[key] as number;
    if (input.valueAsNumber !== v) input.value = String(v);
    const text = fmt(v);
    out.textContent = text;
    input.setAttribute('aria-valuetext', text);
  };
  input.addEventListener('input', () => ctx.set({ [key]: input.valueAsNumber } as Partial<ParamValues<S>>));
  input.addEventListener('change', () =>
    ctx.set({ [key]: input.valueAsNumber } as Partial<ParamValues<S>>, { commit: true }),
  );
  follow(ctx, show);
  return input;
}

/** Call `show` with the params now and after every change, from anywhere (Reset, Undo, the other window). */
export function follow<S extends ParamSpec>(ctx: SlideContext<S>, show: (p: ParamValues<S>) => void): void {
  ctx.onParams(show);
  show(ctx.params);
}

/** A checkbox bound to a bool param. */
export function toggle<S extends ParamSpec>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'bool'>,
  label: string,
): HTMLInputElement {
  const wrap = el('label', 'control control-toggle', parent);
  const input = el('input', '', wrap);
  input.type = 'checkbox';
  el('span', '', wrap, label);
  input.addEventListener('change', () =>
    ctx.set({ [key]: input.checked } as Partial<ParamValues<S>>, { commit: true }),
  );
  follow(ctx, (p) => (input.checked = p[key] as boolean));
  return input;
}

/** A group of radio buttons bound to an enum param (each option labelled as the lecture names it). */
export function choices<S extends ParamSpec>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'enum'>,
  legend: string,
  labels: Record<string, string>,
): HTMLFieldSetElement {
  const field = ctx.spec[key] as { options: readonly string[] };
  const fs = el('fieldset', 'control control-choices', parent);
  el('legend', '', fs, legend);
  const name = nextId('c');
  const inputs = field.options.map((opt) => {
    const lab = el('label', '', fs);
    const input = el('input', '', lab);
    input.type = 'radio';
    input.name = name;
    input.value = opt;
    el('span', '', lab, labels[opt] ?? opt);
    input.addEventListener('change', () => {
      if (input.checked) ctx.set({ [key]: opt } as Partial<ParamValues<S>>, { commit: true });
    });
    return input;
  });
  follow(ctx, (p) => inputs.forEach((i) => (i.checked = i.value === p[key])));
  return fs;
}

/** A plain button. */
export function button(
  parent: HTMLElement,
  label: string,
  onClick: () => void,
  className = '',
): HTMLButtonElement {
  const b = el('button', `control-button${className ? ' ' + className : ''}`, parent, label);
  b.type = 'button';
  b.addEventListener('click', onClick);
  return b;
}

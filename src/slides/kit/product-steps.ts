import type { Matrix4 } from '../../math';
import { num } from '../../scene/formula/formula';
import { button } from './controls';
import { el } from './layout';
import { taggedMatrix } from './matrix-entries';
import type { KeysOfKind, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';
import './product-steps.css';
import kitText from './text';

/**
 * A matrix product A × B = C built entry by entry: the state holds how many entries of C are
 * built (an int param 0..16, row by row); the last one built is explained as its four products.
 */

/** Row and column of the k-th entry (1-based count, row by row); null before the first. */
export function stepEntry(k: number): [number, number] | null {
  return k >= 1 && k <= 16 ? [Math.floor((k - 1) / 4), (k - 1) % 4] : null;
}

/** C with the first k entries (row by row) shown and the rest a dot, every entry tagged. */
export function partialMatrix(c: Matrix4, k: number, tag: string, digits: number): string {
  return taggedMatrix(
    c.map((row, r) => row.map((v, j) => (4 * r + j < k ? num(v, digits) : '\\cdot'))),
    tag,
  );
}

/** The k-th entry's sum: a_{r1} b_{1c} + … + a_{r4} b_{4c} = c_{rc}, the numbers of the product. */
export function sumTex(a: Matrix4, b: Matrix4, c: Matrix4, k: number, name: string, digits: number): string {
  const at = stepEntry(k);
  if (!at) return `\\text{${kitText.product.eachEntry}}`;
  const [r, j] = at;
  const f = (v: number): string => (v < 0 ? `(${num(v, digits)})` : num(v, digits));
  const terms = [0, 1, 2, 3].map((i) => `${f(a[r]![i]!)}\\cdot ${f(b[i]![j]!)}`);
  return `${name}_{${r + 1}${j + 1}} = ${terms.join(' + ')} = ${num(c[r]![j]!, digits)}`;
}

/** Buttons that move the count: back one entry, forward one, all sixteen; and where we are. */
export function productSteps<S extends ParamSpec>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'int'>,
  what: string,
): HTMLElement {
  const bar = el('div', 'product-steps', parent);
  const get = (): number => ctx.params[key] as number;
  const put = (k: number): void =>
    ctx.set({ [key]: Math.max(0, Math.min(16, k)) } as Partial<ParamValues<S>>, { commit: true });
  button(bar, kitText.product.back, () => put(get() - 1)).setAttribute(
    'aria-label',
    kitText.product.backAria(what),
  );
  button(bar, kitText.product.next, () => put(get() + 1)).setAttribute(
    'aria-label',
    kitText.product.nextAria(what),
  );
  button(bar, kitText.product.all, () => put(16)).setAttribute('aria-label', kitText.product.allAria(what));
  button(bar, kitText.product.clear, () => put(0)).setAttribute(
    'aria-label',
    kitText.product.clearAria(what),
  );
  const where = el('output', 'product-steps-where', bar);
  const show = (): void => {
    where.textContent = kitText.product.where(get());
  };
  ctx.onParams(show);
  show();
  return bar;
}

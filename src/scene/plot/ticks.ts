/** Where a plot's ticks go and how their labels read: nice steps, decades on log axes, short numbers. */

/** Numbers for tick labels: short, and without float noise. */
export function formatTick(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e4 || a < 1e-3) {
    const e = Math.round(Math.log10(a));
    if (Math.abs(a - 10 ** e) < 1e-9 * a) return `10${superscript(e)}`;
    return v.toExponential(1);
  }
  return String(Number(v.toPrecision(4)));
}

function superscript(n: number): string {
  const digits = '⁰¹²³⁴⁵⁶⁷⁸⁹';
  return (n < 0 ? '⁻' : '') + String(Math.abs(n)).replace(/\d/g, (d) => digits[Number(d)]!);
}

/** Evenly spaced "nice" ticks covering [lo, hi]. */
export function niceTicks(lo: number, hi: number, count = 5): number[] {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return [lo];
  const raw = span / Math.max(1, count);
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) ?? raw;
  const out: number[] = [];
  for (let v = Math.ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    out.push(Number(v.toPrecision(12)));
  }
  return out;
}

/** The powers of ten inside [lo, hi], for a logarithmic axis. */
export function decades(r: readonly [number, number]): number[] {
  const out: number[] = [];
  for (let e = Math.ceil(Math.log10(r[0]) - 1e-9); e <= Math.floor(Math.log10(r[1]) + 1e-9); e++)
    out.push(Number(`1e${e}`)); // 10 ** -4 is 0.00009999999999999999
  return out;
}

/** A tick label placed along an axis at fraction f of the plot box. */
export function tickLabel(text: string, axis: 'x' | 'y', f: number): HTMLElement {
  const el = document.createElement('span');
  el.className = `tick tick-${axis}`;
  el.textContent = text;
  if (axis === 'x') el.style.left = `${(f * 100).toFixed(2)}%`;
  else el.style.top = `${(f * 100).toFixed(2)}%`;
  return el;
}

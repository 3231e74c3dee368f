import { currentLocale } from './catalogue';

/**
 * Numbers in prose, formatted by `Intl` for the language shown. Coordinates in a permalink, code
 * and formulas never go through here: they stay as the code writes them.
 */

const cache = new Map<string, Intl.NumberFormat>();

function formatter(key: string, make: (locale: string) => Intl.NumberFormat): Intl.NumberFormat {
  const locale = currentLocale();
  const k = `${locale}|${key}`;
  let f = cache.get(k);
  if (!f) cache.set(k, (f = make(locale)));
  return f;
}

/**
 * `x` with exactly `digits` decimals (like `toFixed`), grouped only from five digits on (10,000),
 * or always (1,000) with `group`; a true minus sign (−) with `minus`. Not finite → "–".
 */
export function num(x: number, digits = 0, opts: { minus?: boolean; group?: boolean } = {}): string {
  if (!Number.isFinite(x)) return '–';
  const grouping = opts.group ? 'always' : 'min2';
  const f = formatter(
    `n${digits}${grouping}`,
    (locale) =>
      new Intl.NumberFormat(locale, {
        minimumFractionDigits: digits,
        maximumFractionDigits: digits,
        useGrouping: grouping,
      }),
  );
  const s = f.format(x);
  return opts.minus ? s.replace('-', '\u2212') : s;
}

/** `x` (a fraction: 0.25) as a percentage with `digits` decimals, as `Intl` writes it ("25%"). */
export function percent(x: number, digits = 0): string {
  if (!Number.isFinite(x)) return '–';
  const f = formatter(
    `p${digits}`,
    (locale) =>
      new Intl.NumberFormat(locale, {
        style: 'percent',
        minimumFractionDigits: digits,
        maximumFractionDigits: digits,
      }),
  );
  return f.format(x);
}

/** A list in the language's way: "a, b and c" / "a、b 和 c". */
export function list(items: readonly string[], type: 'conjunction' | 'disjunction' = 'conjunction'): string {
  const locale = currentLocale();
  return new Intl.ListFormat(locale, { style: 'long', type }).format(items);
}

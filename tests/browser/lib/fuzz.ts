import fc from 'fast-check';

export type Field =
  | { kind: 'number' | 'int'; min: number; max: number }
  | { kind: 'bool' }
  | { kind: 'enum'; options: string[] }
  | { kind: 'points'; dimension: number; minLength: number; maxLength: number; min: number; max: number };

/** Values for one field: mostly plausible, some out of range, some garbage, coincident points. */
function fieldValue(f: Field): fc.Arbitrary<string> {
  const junk = fc.constantFrom(
    '',
    'NaN',
    '1e309',
    '-1e309',
    'Infinity',
    '%E0%A4%A',
    '__proto__',
    '0x10',
    ' 1',
    '1;2',
    ',,,',
    '%00',
  );
  const num = fc.double({ min: -1e6, max: 1e6, noNaN: true }).map(String);
  const near = (lo: number, hi: number): fc.Arbitrary<string> =>
    fc
      .double({ min: lo - (hi - lo), max: hi + (hi - lo), noNaN: true })
      .map((v) => String(Number(v.toFixed(4))));
  switch (f.kind) {
    case 'number':
    case 'int':
      return fc.oneof(
        { weight: 6, arbitrary: near(f.min, f.max) },
        { weight: 1, arbitrary: num },
        { weight: 1, arbitrary: junk },
      );
    case 'bool':
      return fc.oneof(fc.constantFrom('0', '1', 'true', 'false'), junk);
    case 'enum':
      return fc.oneof(
        { weight: 4, arbitrary: fc.constantFrom(...f.options) },
        { weight: 1, arbitrary: junk },
      );
    case 'points': {
      const coord = fc.oneof({ weight: 8, arbitrary: near(f.min, f.max) }, { weight: 1, arbitrary: junk });
      const point = fc
        .array(coord, { minLength: f.dimension, maxLength: f.dimension })
        .map((c) => c.join(','));
      const list = fc.array(point, { minLength: Math.max(0, f.minLength - 1), maxLength: f.maxLength + 1 });
      const same = point.map((p) => Array.from({ length: Math.max(1, f.minLength) }, () => p));
      return fc
        .oneof({ weight: 5, arbitrary: list }, { weight: 1, arbitrary: same })
        .map((ps) => ps.join(';'));
    }
  }
}

/** `count` seeded permalink queries for a slide's param spec. */
export function fuzzQueries(spec: Record<string, Field>, seed: number, count: number): string[] {
  const keys = Object.keys(spec);
  const q = fc
    .tuple(...keys.map((k) => fc.option(fieldValue(spec[k]!), { nil: undefined, freq: 3 })))
    .map((vals) =>
      keys
        .flatMap((k, i) => (vals[i] === undefined ? [] : [`${k}=${encodeURIComponent(vals[i]!)}`]))
        .join('&'),
    );
  return fc.sample(q, { seed, numRuns: count });
}

import type {
  IntField,
  NumberField,
  ParamField,
  ParamSpec,
  ParamValues,
  PointsField,
} from '../../slides/kit/schema';

/**
 * The value rules of a slide's state: quantise, clamp, defaults, equality, and the one cross-field
 * rule (`atLeast`). Two doors: `clampParams` for anything from outside (a sync message, storage),
 * which validates every field and never throws; `applyPatch` for a trusted local change (a slider,
 * a drag), which only quantises the fields it changes (dropping a NaN or a list of the wrong
 * shape) and keeps every other value as it was.
 */

/** Grid of `number` fields without a step and of `points` coordinates. */
const GRID = 1e4;
/** Beyond this magnitude x·1e4 loses integer precision: the value is already coarser than the grid. */
const GRID_LIMIT = 2 ** 50 / GRID;

export type AnyValue = number | boolean | string | number[][];

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));

/** Nearest multiple of 1e-4 (k / 1e4 is the double nearest that decimal: no noise). */
function toGrid(x: number): number {
  return Math.abs(x) < GRID_LIMIT ? Math.round(x * GRID) / GRID : x;
}

/** Removes the noise of `min + k·step` (0.1 + 3·0.2 = 0.7000000000000001 → 0.7). */
function denoise(x: number): number {
  return Number(x.toPrecision(15));
}

/**
 * Clamp, snap, clamp again: idempotent even when min or max is off the grid
 * (the second clamp keeps the result in range, the first keeps snapping monotone).
 */
function quantise(field: NumberField | IntField, x: number): number {
  const { min, max } = field;
  if (x === field.default) return x + 0; // the default is valid even when it is off the grid
  const c = clamp(x, min, max);
  let q: number;
  if (field.kind === 'int') q = Math.round(c);
  else if (field.step !== undefined) q = denoise(min + Math.round((c - min) / field.step) * field.step);
  else q = toGrid(c);
  return clamp(q, min, max) + 0; // + 0 turns -0 into 0
}

const coord = (field: PointsField, c: number): number =>
  clamp(toGrid(clamp(c, field.min, field.max)), field.min, field.max) + 0;

/**
 * Each coordinate like an unstepped number; a list exactly equal to the default stays the default.
 * A point already on the grid keeps its array, so a drag of one point leaves the others' arrays
 * (and whatever follows them by identity, a handle) untouched.
 */
function quantisePoints(field: PointsField, raw: readonly (readonly number[])[]): number[][] {
  if (valueEqual(field, raw, field.default)) return raw.map((p) => p.map((c) => c + 0));
  return raw.map((p) =>
    p.every((c) => coord(field, c) === c && !Object.is(c, -0))
      ? (p as number[])
      : p.map((c) => coord(field, c)),
  );
}

function copyDefault(field: ParamField): AnyValue {
  return field.kind === 'points' ? field.default.map((p) => [...p]) : field.default;
}

/** Values built field by field; a field `value` leaves undefined gets (a copy of) its default. */
export function valuesFrom<S extends ParamSpec>(
  spec: S,
  value: (key: string, field: ParamField) => AnyValue | undefined,
): ParamValues<S> {
  // Object.fromEntries defines own data properties: even a spec key "__proto__" cannot touch a prototype.
  return Object.fromEntries(
    Object.keys(spec).map((key) => {
      const field = spec[key] as ParamField;
      return [key, value(key, field) ?? copyDefault(field)];
    }),
  ) as ParamValues<S>;
}

/** The default values of a spec, as a fresh deep copy on every call. */
export function defaults<S extends ParamSpec>(spec: S): ParamValues<S> {
  return valuesFrom(spec, () => undefined);
}

/** A structured-clone value → the field's quantised value, or undefined if it is not acceptable. */
function clampValue(field: ParamField, v: unknown): AnyValue | undefined {
  switch (field.kind) {
    case 'number':
    case 'int':
      return typeof v === 'number' && Number.isFinite(v) ? quantise(field, v) : undefined;
    case 'bool':
      return typeof v === 'boolean' ? v : undefined;
    case 'enum':
      return typeof v === 'string' && field.options.includes(v) ? v : undefined;
    case 'points': {
      if (!Array.isArray(v) || v.length < field.minLength || v.length > field.maxLength) return undefined;
      const out: number[][] = [];
      for (let i = 0; i < v.length; i++) {
        const p: unknown = v[i]; // indexed reads: no (possibly patched) iterator
        if (!Array.isArray(p) || p.length !== field.dimension) return undefined;
        const q: number[] = [];
        for (let j = 0; j < p.length; j++) {
          const c: unknown = p[j];
          if (typeof c !== 'number' || !Number.isFinite(c)) return undefined;
          q.push(c);
        }
        out.push(q);
      }
      return quantisePoints(field, out);
    }
  }
}

/** A parsed field value (text already turned into numbers) → quantised, for the URL codec. */
export function quantiseParsed(field: ParamField, v: AnyValue): AnyValue {
  if (field.kind === 'number' || field.kind === 'int') return quantise(field, v as number);
  if (field.kind === 'points') return quantisePoints(field, v as number[][]);
  return v;
}

/**
 * Any value (a BroadcastChannel payload, storage) → valid values, field by field.
 * Only own properties named like a spec field are read; a field whose value has the wrong type,
 * is not finite, is not an option, or is a points list of the wrong length or shape gets its
 * default; numbers are quantised and clamped; `atLeast` pairs are put in order. Getters that throw
 * and proxies are tolerated. The result shares no arrays with the input. Never throws.
 */
export function clampParams<S extends ParamSpec>(spec: S, input: unknown): ParamValues<S> {
  try {
    if (typeof input !== 'object' || input === null || Array.isArray(input)) return defaults(spec);
  } catch {
    return defaults(spec); // Array.isArray throws on a revoked proxy
  }
  const values = valuesFrom(spec, (key, field) => {
    try {
      return !Object.hasOwn(input, key)
        ? undefined
        : clampValue(field, (input as Record<string, unknown>)[key]);
    } catch {
      return undefined;
    }
  });
  return inOrder(spec, values, new Set());
}

/**
 * A trusted local change: the fields in `patch` quantised, every other value kept as it is (the
 * same arrays), then `atLeast` pairs put in order, the field just moved pushing the other along.
 * A key the spec does not have is ignored.
 */
export function applyPatch<S extends ParamSpec>(
  spec: S,
  current: ParamValues<S>,
  patch: Partial<ParamValues<S>>,
): ParamValues<S> {
  const next = { ...current } as Record<string, AnyValue>;
  const moved = new Set<string>();
  for (const key of Object.keys(patch)) {
    const field = spec[key];
    const v = (patch as Record<string, AnyValue | undefined>)[key];
    if (!field || v === undefined || !wellFormed(field, v)) continue;
    next[key] = quantiseParsed(field, v);
    moved.add(key);
  }
  return inOrder(spec, next as ParamValues<S>, moved);
}

/**
 * The cheap shape check a trusted change still gets: a slide's arithmetic on a degenerate drag
 * (a zero-size panel, coincident points) must not put NaN into the state, or a list of the wrong
 * length into a fixed-size points field. A change that fails it is dropped.
 */
function wellFormed(field: ParamField, v: AnyValue): boolean {
  switch (field.kind) {
    case 'number':
    case 'int':
      return typeof v === 'number' && Number.isFinite(v);
    case 'points':
      return (
        Array.isArray(v) &&
        v.length >= field.minLength &&
        v.length <= field.maxLength &&
        v.every((p) => p.length === field.dimension && p.every(Number.isFinite))
      );
    case 'bool':
      return typeof v === 'boolean';
    case 'enum':
      return typeof v === 'string' && field.options.includes(v);
  }
}

/**
 * Every `hi.atLeast = lo` pair in order: when lo > hi, the field that moved wins (lo moved: hi is
 * pushed up to it; otherwise lo comes down to hi), so a slider never fights the hand and a URL with
 * the two crossed opens at hi, hi.
 */
export function inOrder<S extends ParamSpec>(
  spec: S,
  values: ParamValues<S>,
  moved: ReadonlySet<string>,
): ParamValues<S> {
  const v = values as Record<string, AnyValue>;
  for (const [hi, field] of Object.entries(spec)) {
    if (field.kind !== 'number' || field.atLeast === undefined) continue;
    const lo = field.atLeast;
    const a = v[lo] as number;
    const b = v[hi] as number;
    if (!(a > b)) continue;
    if (moved.has(lo) && !moved.has(hi)) v[hi] = a;
    else v[lo] = b;
  }
  return values;
}

/** Two values of one field are the same (points compared coordinate by coordinate). */
export function valueEqual(field: ParamField, a: unknown, b: unknown): boolean {
  if (field.kind !== 'points') return a === b;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  return a.every((p: unknown, i) => {
    const q: unknown = b[i];
    return Array.isArray(p) && Array.isArray(q) && p.length === q.length && p.every((c, j) => c === q[j]);
  });
}

/** True when every field of the spec has the same value in a and b (points compared deeply). */
export function paramsEqual<S extends ParamSpec>(spec: S, a: ParamValues<S>, b: ParamValues<S>): boolean {
  const x = a as Record<string, unknown>;
  const y = b as Record<string, unknown>;
  return Object.keys(spec).every((key) => valueEqual(spec[key] as ParamField, x[key], y[key]));
}

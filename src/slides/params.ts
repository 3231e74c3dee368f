/**
 * Typed, URL-safe slide parameters.
 *
 * A slide declares its interactive state as a `ParamSpec` (one field per value, with a default and a
 * range). The deck writes the state into the permalink (`#/<slide-id>?n=5&pts=0.1,0.2;0.3,-0.4`),
 * reads it back on load, mirrors it between windows and resets it. Everything that comes from outside
 * (a URL, a BroadcastChannel payload) goes through `parseParams` or `clampParams`, which never throw:
 * each field that is missing, malformed or hostile falls back to its default, and every number is
 * quantised and clamped, so `parseParams(spec, serializeParams(spec, v))` deep-equals `v`.
 *
 * Quantisation: `number` with a step → nearest `min + k·step`; `number` without a step and every
 * `points` coordinate → nearest multiple of 1e-4; `int` → nearest integer; then clamped to [min, max],
 * floating noise removed (0.30000000000000004 → 0.3) and -0 turned into 0. A field's default is
 * always valid, even off the grid (a points list only when it equals the default list as a whole).
 */

/** One field of a slide's state: its kind, default and admissible range. */
export type ParamField =
  | {
      readonly kind: 'number';
      readonly default: number;
      readonly min: number;
      readonly max: number;
      readonly step?: number;
      readonly label?: string;
    }
  | {
      readonly kind: 'int';
      readonly default: number;
      readonly min: number;
      readonly max: number;
      readonly label?: string;
    }
  | { readonly kind: 'bool'; readonly default: boolean; readonly label?: string }
  | {
      readonly kind: 'enum';
      readonly default: string;
      readonly options: readonly string[];
      readonly label?: string;
    }
  | {
      readonly kind: 'points';
      readonly default: readonly (readonly number[])[];
      readonly dimension: number;
      readonly minLength: number;
      readonly maxLength: number;
      readonly min: number;
      readonly max: number;
      readonly label?: string;
    };

/** A slide's parameter declaration: field name → field, in display and URL order. */
export type ParamSpec = Readonly<Record<string, ParamField>>;

/** The value type of one field: number, boolean, the union of an enum's options, or `number[][]`. */
export type ParamValue<F extends ParamField> = F extends { readonly kind: 'bool' }
  ? boolean
  : F extends { readonly kind: 'enum'; readonly options: readonly (infer O extends string)[] }
    ? O
    : F extends { readonly kind: 'points' }
      ? number[][]
      : number;

/** The plain object holding one value per field of a spec. */
export type ParamValues<S extends ParamSpec> = { [K in keyof S]: ParamValue<S[K]> };

type NumberField = Extract<ParamField, { kind: 'number' }>;
type IntField = Extract<ParamField, { kind: 'int' }>;
type BoolField = Extract<ParamField, { kind: 'bool' }>;
type EnumField<O extends readonly string[]> = {
  readonly kind: 'enum';
  readonly default: O[number];
  readonly options: O;
  readonly label?: string;
};
type PointsField = Extract<ParamField, { kind: 'points' }>;

/** Longest query `parseParams` looks at; anything longer yields all defaults without being scanned. */
const MAX_QUERY_LENGTH = 8192;
/** Grid of `number` fields without a step and of `points` coordinates. */
const GRID = 1e4;
/** Beyond this magnitude x·1e4 loses integer precision: the value is already coarser than the grid. */
const GRID_LIMIT = 2 ** 50 / GRID;
/** Default `maxLength` of a points field: keeps permalinks well under `MAX_QUERY_LENGTH`. */
const DEFAULT_MAX_POINTS = 64;
/** A decimal number, optionally signed, with optional fraction and exponent; nothing else. */
const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;

function fail(fn: string, message: string): never {
  throw new RangeError(`${fn}: ${message}`);
}

function checkRange(fn: string, def: number, min: number, max: number): void {
  if (!Number.isFinite(min) || !Number.isFinite(max) || min > max) {
    fail(fn, `needs finite min <= max, got min=${min}, max=${max}`);
  }
  if (!Number.isFinite(def) || def < min || def > max) fail(fn, `default ${def} is outside [${min}, ${max}]`);
}

function withLabel<T extends object>(field: T, label: string | undefined): T {
  return Object.freeze(label === undefined ? field : { ...field, label });
}

/** A real-valued field; with `step` the value snaps to `min + k·step`, else to 1e-4. */
export function num(def: number, min: number, max: number, step?: number, label?: string): NumberField {
  checkRange('num', def, min, max);
  if (step !== undefined && !(Number.isFinite(step) && step > 0))
    fail('num', `step must be finite and > 0, got ${step}`);
  const field: NumberField =
    step === undefined
      ? { kind: 'number', default: def + 0, min, max }
      : { kind: 'number', default: def + 0, min, max, step };
  return withLabel(field, label);
}

/** An integer field in [min, max]. */
export function int(def: number, min: number, max: number, label?: string): IntField {
  checkRange('int', def, min, max);
  if (![def, min, max].every(Number.isInteger))
    fail('int', `default, min and max must be integers, got ${def}, ${min}, ${max}`);
  return withLabel<IntField>({ kind: 'int', default: def + 0, min, max }, label);
}

/** An on/off field (written to the URL as 1/0). */
export function bool(def: boolean, label?: string): BoolField {
  return withLabel<BoolField>({ kind: 'bool', default: def }, label);
}

/** One of a fixed list of strings; the value type is the union of the options. */
export function choice<const O extends readonly string[]>(
  def: O[number],
  options: O,
  label?: string,
): EnumField<O> {
  if (options.length === 0) fail('choice', 'needs at least 1 option');
  if (!options.includes(def)) fail('choice', `default "${def}" is not one of the options`);
  return withLabel<EnumField<O>>(
    { kind: 'enum', default: def, options: Object.freeze([...options]) as unknown as O },
    label,
  );
}

/**
 * A list of points (control points, keyframes), each of `dimension` coordinates in [min, max].
 * `dimension` is `def[0].length` (or `opts.dimension` when the default list is empty);
 * `minLength` defaults to 0 and `maxLength` to 64.
 */
export function points(
  def: readonly (readonly number[])[],
  opts: {
    min: number;
    max: number;
    minLength?: number;
    maxLength?: number;
    dimension?: number;
    label?: string;
  },
): PointsField {
  const { min, max } = opts;
  const minLength = opts.minLength ?? 0;
  const maxLength = opts.maxLength ?? Math.max(DEFAULT_MAX_POINTS, minLength);
  const dimension = opts.dimension ?? def[0]?.length ?? 0;
  checkRange('points', min, min, max);
  if (!Number.isInteger(dimension) || dimension < 1)
    fail('points', `dimension must be an integer >= 1, got ${dimension}`);
  if (
    !Number.isInteger(minLength) ||
    !Number.isInteger(maxLength) ||
    minLength < 0 ||
    minLength > maxLength
  ) {
    fail('points', `needs integers 0 <= minLength <= maxLength, got ${minLength}, ${maxLength}`);
  }
  if (def.length < minLength || def.length > maxLength) {
    fail('points', `default has ${def.length} points, needs ${minLength} to ${maxLength}`);
  }
  for (const [i, p] of def.entries()) {
    if (p.length !== dimension)
      fail('points', `default point ${i} has ${p.length} coordinates, needs ${dimension}`);
    for (const c of p)
      if (!Number.isFinite(c) || c < min || c > max)
        fail('points', `default point ${i} is outside [${min}, ${max}]`);
  }
  const frozen = Object.freeze(def.map((p) => Object.freeze(p.map((c) => c + 0))));
  return withLabel<PointsField>(
    { kind: 'points', default: frozen, dimension, minLength, maxLength, min, max },
    opts.label,
  );
}

// ---------------------------------------------------------------- quantisation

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
  else if (field.step !== undefined && Number.isFinite(field.step) && field.step > 0) {
    q = denoise(min + Math.round((c - min) / field.step) * field.step);
  } else q = toGrid(c);
  return clamp(q, min, max) + 0; // + 0 turns -0 into 0
}

/** Each coordinate like an unstepped number; a list exactly equal to the default stays the default. */
function quantisePoints(field: PointsField, raw: number[][]): number[][] {
  if (valueEqual(field, raw, field.default)) return raw.map((p) => p.map((c) => c + 0));
  const { min, max } = field;
  return raw.map((p) => p.map((c) => clamp(toGrid(clamp(c, min, max)), min, max) + 0));
}

// ---------------------------------------------------------------- values

type AnyValue = number | boolean | string | number[][];

function copyDefault(field: ParamField): AnyValue {
  return field.kind === 'points' ? field.default.map((p) => [...p]) : field.default;
}

function build<S extends ParamSpec>(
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
  return build(spec, () => undefined);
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

/**
 * Any value (e.g. a BroadcastChannel or postMessage payload) → valid values, field by field.
 * Only own properties named like a spec field are read; a field whose value has the wrong type,
 * is not finite, is not an option, or is a points list of the wrong length or shape gets its
 * default; numbers are quantised and clamped. Getters that throw and proxies are tolerated.
 * The result shares no arrays with the input. Never throws.
 */
export function clampParams<S extends ParamSpec>(spec: S, input: unknown): ParamValues<S> {
  try {
    if (typeof input !== 'object' || input === null || Array.isArray(input)) return defaults(spec);
  } catch {
    return defaults(spec); // Array.isArray throws on a revoked proxy
  }
  return build(spec, (key, field) => {
    try {
      return Object.hasOwn(input, key)
        ? clampValue(field, (input as Record<string, unknown>)[key])
        : undefined;
    } catch {
      return undefined;
    }
  });
}

// ---------------------------------------------------------------- URL text

/** `decodeURIComponent` that returns null instead of throwing (e.g. on `%E0%A4%A` or a lone surrogate). */
export function safeDecode(s: string): string | null {
  try {
    return decodeURIComponent(s);
  } catch {
    return null;
  }
}

/** A strictly decimal number (no hex, no blanks, no empty string) that is finite, else undefined. */
function parseNumber(s: string): number | undefined {
  if (!NUMBER_RE.test(s)) return undefined;
  const x = Number(s);
  return Number.isFinite(x) ? x : undefined;
}

/** Decoded URL text → the field's quantised value, or undefined if it is not acceptable. */
function parseValue(field: ParamField, s: string): AnyValue | undefined {
  switch (field.kind) {
    case 'number':
    case 'int': {
      const x = parseNumber(s);
      return x === undefined ? undefined : quantise(field, x);
    }
    case 'bool':
      return s === '1' || s === 'true' ? true : s === '0' || s === 'false' ? false : undefined;
    case 'enum':
      return field.options.includes(s) ? s : undefined;
    case 'points': {
      const pts = s === '' ? [] : s.split(';');
      if (pts.length < field.minLength || pts.length > field.maxLength) return undefined;
      const out: number[][] = [];
      for (const p of pts) {
        const cs = p.split(',');
        if (cs.length !== field.dimension) return undefined;
        const q: number[] = [];
        for (const c of cs) {
          const x = parseNumber(c);
          if (x === undefined) return undefined;
          q.push(x);
        }
        out.push(q);
      }
      return quantisePoints(field, out);
    }
  }
}

/**
 * A query string (`n=5&show=0&pts=0.1,0.2;0.3,-0.4`, a leading `?` allowed) → valid values.
 * Keys and values are percent-decoded safely (`+` is not a space); unknown keys are ignored;
 * a field that is absent or whose every occurrence is invalid gets its default; when a key occurs
 * more than once the last valid occurrence wins. A query longer than 8192 characters yields all
 * defaults without being scanned. Never throws.
 */
export function parseParams<S extends ParamSpec>(spec: S, query: string): ParamValues<S> {
  if (typeof query !== 'string' || query.length > MAX_QUERY_LENGTH) return defaults(spec);
  const fields = new Map<string, ParamField>(Object.keys(spec).map((k) => [k, spec[k] as ParamField]));
  const found = new Map<string, AnyValue>();
  const body = query.startsWith('?') ? query.slice(1) : query;
  for (const pair of body.split('&')) {
    const eq = pair.indexOf('=');
    const key = safeDecode(eq < 0 ? pair : pair.slice(0, eq));
    const field = key === null ? undefined : fields.get(key);
    if (key === null || field === undefined || eq < 0) continue;
    const text = safeDecode(pair.slice(eq + 1));
    const value = text === null ? undefined : parseValue(field, text);
    if (value !== undefined) found.set(key, value);
  }
  return build(spec, (key) => found.get(key));
}

function formatValue(field: ParamField, v: AnyValue): string {
  switch (field.kind) {
    case 'bool':
      return v ? '1' : '0';
    case 'enum':
      return encodeURIComponent(v as string);
    case 'points': // numbers print as [0-9.e+-]: only "+" needs escaping; "," and ";" stay readable
      return (v as number[][]).map((p) => p.map((c) => encodeURIComponent(String(c))).join(',')).join(';');
    default:
      return encodeURIComponent(String(v)); // shortest round-trip decimal
  }
}

function valueEqual(field: ParamField, a: unknown, b: unknown): boolean {
  if (field.kind !== 'points') return a === b;
  if (!Array.isArray(a) || !Array.isArray(b) || a.length !== b.length) return false;
  return a.every((p: unknown, i) => {
    const q: unknown = b[i];
    return Array.isArray(p) && Array.isArray(q) && p.length === q.length && p.every((c, j) => c === q[j]);
  });
}

/**
 * Values → the query part of a permalink: only fields that differ from their default, in spec
 * order, `""` when all are default. Values are first passed through `clampParams`, so the output
 * always parses back to exactly what is on screen.
 */
export function serializeParams<S extends ParamSpec>(spec: S, values: ParamValues<S>): string {
  const clean = clampParams(spec, values) as Record<string, AnyValue>;
  const parts: string[] = [];
  for (const key of Object.keys(spec)) {
    const field = spec[key] as ParamField;
    const v = clean[key] as AnyValue;
    if (!valueEqual(field, v, field.default))
      parts.push(`${encodeURIComponent(key)}=${formatValue(field, v)}`);
  }
  return parts.join('&');
}

/** True when every field of the spec has the same value in a and b (points compared deeply). */
export function paramsEqual<S extends ParamSpec>(spec: S, a: ParamValues<S>, b: ParamValues<S>): boolean {
  const x = a as Record<string, unknown>;
  const y = b as Record<string, unknown>;
  return Object.keys(spec).every((key) => valueEqual(spec[key] as ParamField, x[key], y[key]));
}

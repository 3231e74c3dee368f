/**
 * A slide's state, declared once: one field per value, with its default and its range. The deck
 * keeps the values (deck/state/state.ts), writes them into the permalink and reads them back
 * (deck/url/codec.ts), mirrors them to the speaker view and resets them; slides only declare the
 * fields here and bind controls to them by key (kit/controls.ts, kit/point-handles.ts).
 *
 * Quantisation (applied by the deck to every value it stores): `number` with a step → nearest
 * `min + k·step`; `number` without a step and every `points` coordinate → nearest multiple of 1e-4;
 * `int` → nearest integer; then clamped to [min, max]. A field's default is always valid, even off
 * the grid. `atLeast` ties two number fields (knots t1 ≤ t2): the one the student moved pushes the other.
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
      /** Never below the field of this name (an ordered pair of knots). */
      readonly atLeast?: string;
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

/** The keys of a spec whose fields are of one kind (controls bind to these by name). */
export type KeysOfKind<S extends ParamSpec, K extends ParamField['kind']> = {
  [P in keyof S]: S[P] extends { readonly kind: K } ? P : never;
}[keyof S] &
  string;

export type NumberField = Extract<ParamField, { kind: 'number' }>;
export type IntField = Extract<ParamField, { kind: 'int' }>;
export type BoolField = Extract<ParamField, { kind: 'bool' }>;
export type PointsField = Extract<ParamField, { kind: 'points' }>;
type EnumField<O extends readonly string[]> = {
  readonly kind: 'enum';
  readonly default: O[number];
  readonly options: O;
  readonly label?: string;
};

/** Default `maxLength` of a points field: keeps permalinks well under the codec's query limit. */
const DEFAULT_MAX_POINTS = 64;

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

/**
 * A real-valued field; with `step` the value snaps to `min + k·step`, else to 1e-4.
 * `opts.atLeast` names a number field this one may never be below.
 */
export function num(
  def: number,
  min: number,
  max: number,
  step?: number,
  label?: string,
  opts: { atLeast?: string } = {},
): NumberField {
  checkRange('num', def, min, max);
  if (step !== undefined && !(Number.isFinite(step) && step > 0))
    fail('num', `step must be finite and > 0, got ${step}`);
  const field: NumberField = {
    kind: 'number',
    default: def + 0,
    min,
    max,
    ...(step === undefined ? {} : { step }),
    ...(opts.atLeast === undefined ? {} : { atLeast: opts.atLeast }),
  };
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

/**
 * A spec's cross-field rules hold: every `atLeast` names another number field whose default is
 * not above this one's. Thrown at declaration, so a slide with a broken spec fails its unit test.
 */
export function checkSpec(id: string, spec: ParamSpec): void {
  for (const [key, field] of Object.entries(spec)) {
    if (field.kind !== 'number' || field.atLeast === undefined) continue;
    const lower = spec[field.atLeast];
    if (!lower || lower.kind !== 'number' || field.atLeast === key)
      fail(id, `field "${key}" is atLeast "${field.atLeast}", which is not another number field`);
    if (lower.default > field.default)
      fail(id, `field "${key}" defaults to ${field.default}, below "${field.atLeast}" (${lower.default})`);
  }
}

/** A point of any dimension: a keyframe is a point in parameter space (2-D dot, 3-D object, n-avar pose). */
export type Point = readonly number[];

/** One row of a 4x4 matrix. */
export type Row4 = readonly [number, number, number, number];

/** A 4x4 matrix, four rows of four numbers, row-major exactly as printed in the lecture. */
export type Matrix4 = readonly [Row4, Row4, Row4, Row4];

/** Which one-sided limit to take at a joint between two segments. */
export type Side = 'left' | 'right';

/** Any writable numeric buffer (plain array or typed array) for the allocation-free `*Into` variants. */
export type NumericArray = number[] | Float32Array | Float64Array;

/** Where a global parameter falls: segment `index` and the parameter `localU` in [0, 1] inside it. */
export interface SegmentLocation {
  readonly index: number;
  readonly localU: number;
}

/**
 * A composite curve over a global parameter u in [0, 1]; segment i of n covers [i/n, (i+1)/n].
 * Parameters outside [0, 1] are clamped (NaN counts as 0). Derivatives are with respect to global u.
 */
export interface Curve {
  /** Number of coordinates of each point. */
  readonly dimension: number;
  /** Number of polynomial segments (1 for a Lagrange curve). */
  readonly segments: number;
  /** Polynomial degree of each segment (3 for cubic splines, 1 for linear). */
  readonly degree: number;
  /** The position P(u) as a fresh array. */
  at(u: number): number[];
  /** Writes P(u) into `out` at `offset` (dimension numbers), no allocation; returns `out`. */
  atInto<T extends NumericArray>(u: number, out: T, offset?: number): T;
  /** d^order P / du^order (order 0 is the position); at a joint the right-hand limit (left at u = 1). */
  derivative(u: number, order?: number): number[];
  /** The one-sided limit of d^order P / du^order at u: exact segment limits, no finite differences. */
  derivativeSided(u: number, order: number, side: Side): number[];
  /** Allocation-free derivative: writes d^order P/du^order at u into `out`. */
  derivativeInto<T extends NumericArray>(u: number, order: number, out: T, side?: Side): T;
  /** Segment index and local parameter of a global u (clamped to [0, 1]). */
  segmentOf(u: number): SegmentLocation;
}

/** A curve, or any plain function of u in [0, 1] (used by the arc-length helpers). */
export type CurveLike = Curve | ((u: number) => Point);

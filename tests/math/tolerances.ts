/** Named tolerances for the tests (math first; the scene and deck tests use the few they need). */
/** Algebraic identities that hold up to rounding. */
export const IDENTITY = 1e-12;
/** Relative accuracy of arcLength on a Curve (exact derivatives). */
export const PRECISE_ARC_LENGTH = 1e-12;
/** Relative accuracy promised for arcLength on a smooth plain function (finite-difference derivative). */
export const PLAIN_ARC_LENGTH = 1e-10;
/** Relative rounding of one evaluation of a curve (a few ulps): scales finite-difference error bounds. */
export const EVALUATION_ROUNDING = 4 * Number.EPSILON;
/** Two affine maps and their inverses over coordinates up to 1e3: a few ulps of 1e3, relative. */
export const ROUND_TRIP = 1e-10;
/** Velocity continuity across a phase boundary of an ease, both sides compared at ±1e-9 in t. */
export const CONTINUITY = 1e-7;
/**
 * A largest error read off a 2000-sample scan of [−1, 1]: Runge's error curve is ~1.9·cos over wiggles
 * about 0.1 wide near the ends, so a sample within 5e-4 of the peak sees (2π·5e-4/0.1)²/2 × 1.9 ≈ 1e-3 less.
 */
export const SAMPLING = 1e-3;
/** A central second difference (h = 0.01) of an exact quadratic: only the rounding of s, ~4ε/h² ≈ 1e-11, with room. */
export const SECOND_DIFFERENCE = 1e-9;
/** A central difference (h = 1e-5) of a quadratic is exact but for rounding, ~ε·|P′|/h ≈ 1e-10, with room. */
export const CENTRAL_DIFFERENCE = 1e-8;
/**
 * Lagrange derivatives of order k (the barycentric differentiation matrix) against the power form of a
 * Vandermonde solve, for four points: each order multiplies the solve's rounding by about ten.
 */
export const POWER_FORM_DERIVATIVE: readonly number[] = [IDENTITY, 1e-11, 1e-10, 1e-9];
/** A pose 1e-9 away from a marker: φ(r) = r is Lipschitz, the pose moves by ~1e-9 times the weights' size. */
export const NEAR_MARKER = 1e-6;
/** A number of size up to 2 stored in a Float32Array: relative rounding 2⁻²⁴ ≈ 6e-8, with room. */
export const FLOAT32 = 1e-6;
/** arcLengthAt after uAtArcLength on one table: both linear between the same rows, equal up to rounding, relative to the length. */
export const TABLE_ROUND_TRIP = 1e-9;
/** Spacing error of moveAlong's 'table' method, 200 rows, 1000 points (first order in the row spacing). */
export const TABLE_SPACING = 0.03;
/** Spacing error of moveAlong's 'precise' method, 200 rows, 1000 points (its promise, with a margin). */
export const PRECISE_SPACING = 3e-4;
/** Position error of moveAlong's 'precise' method, relative to the length (cubic inverse, 200 rows). */
export const PRECISE_POSITION = 1e-6;
/** A quantised parameter's distance from its grid, in steps: rounding of min + k·step. */
export const ON_GRID = 1e-6;

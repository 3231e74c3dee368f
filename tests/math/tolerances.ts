/** Named tolerances for the math tests. */
/** Algebraic identities that hold up to rounding. */
export const IDENTITY = 1e-12;
/** Relative accuracy of arcLength on a Curve (exact derivatives). */
export const PRECISE_ARC_LENGTH = 1e-12;
/** Relative accuracy promised for arcLength on a smooth plain function (finite-difference derivative). */
export const PLAIN_ARC_LENGTH = 1e-10;
/** Relative rounding of one evaluation of a curve (a few ulps): scales finite-difference error bounds. */
export const EVALUATION_ROUNDING = 4 * Number.EPSILON;

/** Named tolerances for the math tests. */
/** Algebraic identities that hold up to rounding. */
export const IDENTITY = 1e-12;

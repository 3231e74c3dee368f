import { choice, int, num } from '../schema';

/**
 * The params an exercise adds to its slide (plain data: a slide's metadata spreads them into its
 * schema, so the attempt is in the permalink). `tries` counts checked attempts.
 */
export function attemptParams(): { tries: ReturnType<typeof int> } {
  return { tries: int(0, 0, 999, 'exercise: checked attempts') };
}

/** A typed-in answer in [0, 1] to 0.001 (the arc-length lookup done by hand). */
export function answerParams(): ReturnType<typeof attemptParams> & { ans: ReturnType<typeof num> } {
  return { ...attemptParams(), ans: num(0, 0, 1, 0.001, 'exercise: your u') };
}

/** The three eases, gentlest first: s = sine, l = sine + linear, p = parabolic ('' = not answered). */
export const EASE_ORDERS = ['', 'slp', 'spl', 'lsp', 'lps', 'psl', 'pls'] as const;

export function orderParams(): ReturnType<typeof attemptParams> & {
  order: ReturnType<typeof choice<typeof EASE_ORDERS>>;
} {
  return { ...attemptParams(), order: choice('', EASE_ORDERS, 'exercise: your order') };
}

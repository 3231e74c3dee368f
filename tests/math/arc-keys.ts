/**
 * The speed slides' path keys (the same five as src/slides/kit/arc-path.ts), written out here so the
 * math tests depend on no slide: five keys spaced very unevenly, |P′| from 1.5 to 8.
 */
export const ARC_KEYS: number[][] = [
  [-1.7, -0.55],
  [-1.25, 0.25],
  [-0.85, 0.45],
  [0.55, -0.5],
  [1.7, 0.55],
];

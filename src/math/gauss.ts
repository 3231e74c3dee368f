/** Gauss–Legendre quadrature: k nodes integrate polynomials of degree 2k − 1 exactly. */

/** Nodes and weights on [−1, 1]. */
export interface GaussRule {
  readonly nodes: Float64Array;
  readonly weights: Float64Array;
}

const cache = new Map<number, GaussRule>();

/** The k-point rule on [−1, 1] (Newton iteration on the Legendre polynomial; memoised). */
export function gaussLegendreRule(k: number): GaussRule {
  if (!Number.isInteger(k) || k < 1 || k > 200) {
    throw new RangeError(`gaussLegendreRule: k must be an integer in [1, 200], got ${k}`);
  }
  const hit = cache.get(k);
  if (hit) return hit;
  const nodes = new Float64Array(k);
  const weights = new Float64Array(k);
  for (let i = 0; i < k; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (k + 0.5));
    let dp = 1;
    for (let iter = 0; iter < 100; iter++) {
      let p0 = 1;
      let p1 = x;
      for (let j = 2; j <= k; j++) {
        const p2 = ((2 * j - 1) * x * p1 - (j - 1) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      if (k === 1) p1 = x;
      dp = (k * (x * p1 - p0)) / (x * x - 1);
      if (k === 1) dp = 1;
      const dx = p1 / dp;
      x -= dx;
      if (Math.abs(dx) < 1e-16) break;
    }
    nodes[i] = x;
    weights[i] = 2 / ((1 - x * x) * dp * dp);
  }
  const rule = { nodes, weights };
  cache.set(k, rule);
  return rule;
}

/** ∫_a^b f(x) dx with the k-point Gauss–Legendre rule. */
export function gaussLegendre(f: (x: number) => number, a: number, b: number, k = 8): number {
  const { nodes, weights } = gaussLegendreRule(k);
  const half = (b - a) / 2;
  const mid = (a + b) / 2;
  let sum = 0;
  for (let i = 0; i < k; i++) sum += weights[i]! * f(mid + half * nodes[i]!);
  return sum * half;
}

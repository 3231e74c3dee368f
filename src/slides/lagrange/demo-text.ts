import { messages, num } from '../../i18n';

/** The words of slide `lagrange`'s demo (English, the source). */
export default messages('slides/lagrange/demo-text', {
  bullets: [
    'An n-th degree polynomial fits a curve to n + 1 points: here n = 2, three points',
    'Control points to interpolate: (u₁,\u00a0x₁), (u₂,\u00a0x₂), (u₃,\u00a0x₃)',
    '3 linear equations, 3 unknowns',
    'Called Lagrange interpolation',
  ],
  knotsApart: (i: number, gap: number) =>
    `u${i} and u${i + 1} stop ${gap} apart: at the same u, two equations would ask for two different x (no solution).`,
  eachRow: 'Each row is [u², u, 1] at one knot.',
  describe: (a: string, b: string, c: string, points: readonly (readonly number[])[]) =>
    `A parabola x(u) = ${a}u² + ${b}u + ${c} through the three points ${points.map((p) => `(${num(p[0]!, 2)}, ${num(p[1]!, 2)})`).join(', ')}.`,
});

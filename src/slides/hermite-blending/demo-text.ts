import { messages, num } from '../../i18n';

/** The words of slide `hermite-blending`'s demo (English, the source). */
export default messages('slides/hermite-blending/demo-text', {
  caption: (tangentNote: string) =>
    `P(u) as four weighted vectors, tip to tail from O (full size); tangent ${tangentNote}`,
  parameter: 'Parameter u',
  weight: 'weight',
  describe: (u: number, weights: readonly string[], x: string, y: string) =>
    `At u = ${num(u, 2)} the weights are ${weights.join(', ')} for p1, p2, p′1, p′2; their weighted sum is P(u) = (${x}, ${y}), on the curve.`,
});

import { messages, num } from '../../i18n';

/** The words of slide `linear-spline`'s demo (English, the source). */
export default messages('slides/linear-spline/demo-text', {
  caption: 'Linear piecewise polynomial: segment p1 → p2 highlighted',
  plotCaption: 'Two basis (blending) functions',
  weight: 'weight',
  w1: '1 − u (p1)',
  w2: 'u (p2)',
  describe: (points: number, u: number, x: number, y: number) =>
    `Straight segments through ${points} points. On the first segment at u = ${num(u, 2)}, P is ${num(1 - u, 2)} of p1 plus ${num(u, 2)} of p2: (${num(x, 2)}, ${num(y, 2)}).`,
});

import { messages, num } from '../../i18n';

/** The words of slide `space-curve`'s demo (English, the source). */
export default messages('slides/space-curve/demo-text', {
  viewCaption: 'P(u): drag the background to orbit',
  bullets: ['A Catmull-Rom curve through 6 control points in 3-D'],
  describe: (u: number, x: string, y: string, z: string) =>
    `A 3-D curve through 6 points; at u = ${num(u, 2)} the point is at x = ${x}, y = ${y}, z = ${z}. The plot beside it shows x, y and z as three functions of u.`,
});

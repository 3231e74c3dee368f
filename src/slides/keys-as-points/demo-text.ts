import { messages } from '../../i18n';

/** The words of slide `keys-as-points`'s demo (English, the source). */
export default messages('slides/keys-as-points/demo-text', {
  rigCaption: 'The rig: 5 avars',
  spaceCaption: 'Parameter space (3 of 5 avars)',
  bullets: [
    'Each key is a set of parameters: a point in a high-dimensional space',
    'In-betweens interpolate these points',
  ],
  axes: 'Axes:',
  axisAria: (axis: string) => `avar on the ${axis} axis`,
  pose: 'Pose',
  describeSpace: (axes: readonly string[], t: string, at: readonly string[]) =>
    `Parameter space with axes ${axes.join(', ')}. The four keys are points joined by a smooth Catmull-Rom path; at t = ${t} the moving dot is at ${at.join(', ')}.`,
  hiddenAvars: (names: readonly string[]) =>
    names.length > 1
      ? `${names.join(' and ')} move the arm on the left, not this view: they are not on the cube's axes (pick them under Axes).`
      : `${names.join('')} moves the arm on the left, not this view: it is not on the cube's axes (pick it under Axes).`,
  avarsOfKey: (n: number) => `Avars of key ${n}`,
  describeRig: (n: number) =>
    `A planar arm with a root and three joints, drawn at the current in-between; key ${n}, being edited, is a faint copy, and every key's hand is a labelled dot. The green line is the path of the hand.`,
});

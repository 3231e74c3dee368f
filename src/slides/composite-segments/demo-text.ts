import { messages } from '../../i18n';

/** The words of slide `composite-segments`'s demo (English, the source). */
export default messages('slides/composite-segments/demo-text', {
  names: { linear: 'Linear', catmullRom: 'Catmull-Rom', natural: 'Natural cubic' },
  /** What a joint keeps, for its order −1 (none) to 2. */
  keeps: ['none: a gap', 'C0: position', 'C1: tangent', 'C2: curvature'],
  none: 'none',
  bullets: [
    'Divide a curve into multiple segments',
    'Represent each in a parametric form',
    'Maintain continuity between segments: position, tangent, curvature',
  ],
  joinedBy: 'Segments joined by',
  everyJointKeeps: 'Every joint keeps',
  lastDragMoved: 'Last drag moved',
  caption: 'segments',
  segment: (n: number) => `segment ${n}`,
  moved: (segments: readonly number[], total: number) =>
    `segment${segments.length > 1 ? 's' : ''} ${segments.join(', ')} of ${total} (faint: before)`,
  nothingYet: 'nothing yet: drag a point',
  global:
    'Global: the natural spline keeps curvature (C2) at every joint, and pays for it: a drag moves every segment.',
  local: (most: number) => `Local: a drag moves only the segments next to the point (at most ${most}).`,
  captionOf: (name: string, segments: number, joints: readonly string[]) =>
    `${name}: ${segments} segments, joints ${joints.join(', ')}`,
  describe: (name: string, segments: number, points: number, joints: readonly string[]) =>
    `${name} curve of ${segments} segments through ${points} points. The joints between segments are ${joints.map((k, j) => `${k} at p${j + 2}`).join(', ')}.`,
});

import { messages } from '../../i18n';

/** The words of slide `spatial-keyframing`'s demo (English, the source). */
export default messages('slides/spatial-keyframing/demo-text', {
  /** The key poses' names, markers A to D. */
  poses: ['reach', 'wave', 'droop', 'curl'],
  spaceCaption: 'Markers in 3-D and the cursor',
  poseCaption: 'Blended pose',
  clock: 'playback',
  bullets: ['Associate a key pose with a 3D position', 'Interpolate in pose space'],
  record: '● Record',
  stopRecording: '■ Stop recording',
  playBack: '▶ Play back',
  clear: 'Clear',
  depth: 'Cursor depth z (dragging or the arrow keys move x, y only)',
  recorded: 'Recorded',
  pose: 'Pose',
  overshootNote: (theta1: number, keyHi: number) =>
    `The blend is exact at A–D but overshoots the keys between and beyond them: in the box the markers span, θ1 reaches ${theta1}° though no key exceeds ${keyHi}°. A radial-basis blend is one smooth function through all four keys, and a smooth fit swings past its data, as Lagrange's polynomial did.`,
  beyondKey: (angle: string, value: string, lo: number, hi: number) =>
    `${angle} = ${value} is beyond every key (${lo}° to ${hi}°)`,
  overshootHere: (items: readonly string[]) => `Overshoot here: ${items.join('; ')}.`,
  describePose: (at: string, angles: string) =>
    `The arm blends the four key poses for the cursor at (${at}): joint angles ${angles}.`,
  cursor: 'cursor',
  recordedValue: (n: number, max: number, recording: boolean) =>
    `${n} of ${max} points${recording ? ' (recording: drag the cursor)' : ''}`,
  describeSpace: (names: readonly string[], at: string, path: number) =>
    `Four markers in 3-D, A ${names[0]}, B ${names[1]}, C ${names[2]}, D ${names[3]}, each with a key pose; the cursor is at (${at}).${path ? ` A recorded path of ${path} points.` : ''}`,
});

/** The rig's avars as data (names, ranges, units): what a slide's metadata needs to declare a pose param. */

export interface Avar {
  /** The avar's key in the kit's catalogue (`avars.<key>`), where its name in each language is: `avarName(i)` (rig.ts). */
  readonly key: 'rootX' | 'rootY' | 'shoulder' | 'elbow' | 'wrist';
  /** Its English name (the catalogue's source). */
  readonly name: string;
  /** Short name for tight places (axis pickers, labels). */
  readonly short: string;
  readonly min: number;
  readonly max: number;
  readonly unit: string;
}

/** Avars in pose order. Angles in degrees (readable in the permalink), lengths in world units. */
export const AVARS: readonly Avar[] = [
  { key: 'rootX', name: 'root x', short: 'x', min: -1, max: 1, unit: '' },
  { key: 'rootY', name: 'root y', short: 'y', min: -0.6, max: 0.6, unit: '' },
  { key: 'shoulder', name: 'shoulder θ1', short: 'θ1', min: -180, max: 180, unit: '°' },
  { key: 'elbow', name: 'elbow θ2', short: 'θ2', min: -150, max: 150, unit: '°' },
  { key: 'wrist', name: 'wrist θ3', short: 'θ3', min: -120, max: 120, unit: '°' },
];

/** The range a points param of poses must allow (the widest avar). */
export const POSE_RANGE = { min: -180, max: 180 } as const;

import { points } from './schema';

/**
 * The path shared by the speed-control slides (now-what … speed-pipeline): a Catmull-Rom spline
 * through five keys spaced very unevenly, so that each segment gets the same quarter of u but
 * lengths from 0.4 to 1.8: equal steps of u are visibly unequal along the curve (|P′| from 1.5 to 8).
 */
const ARC_KEYS: readonly (readonly number[])[] = [
  [-1.7, -0.55],
  [-1.25, 0.25],
  [-0.85, 0.45],
  [0.55, -0.5],
  [1.7, 0.55],
];

/** The keys as a slide param (permalinked, draggable). Data only, so a slide's metadata can declare it. */
export function arcKeysParam(): ReturnType<typeof points> {
  return points(ARC_KEYS, { min: -2, max: 2, minLength: 5, maxLength: 5, label: 'keys' });
}

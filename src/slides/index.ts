import type { ParamSpec } from './kit/schema';
import type { Slide } from './types';

/**
 * The lecture in order. Ids are fixed by the issues and deep-linked from course pages: never
 * rename one. Each slide is the default export of `src/slides/<id>.ts`.
 */
export const ORDER = [
  'title',
  'keyframing',
  'keys-as-points',
  'procedures',
  'pros-cons',
  'interpolation-problem',
  'path-through-points',
  'spatial-keyframing',
  'curve-representations',
  'space-curve',
  'choosing-a-curve',
  'continuity',
  'local-vs-global',
  'lagrange',
  'lagrange-wiggle',
  'composite-segments',
  'splines',
  'linear-spline',
  'hermite',
  'hermite-matrix',
  'hermite-blending',
  'bezier',
  'bezier-composite',
  'catmull-rom',
  'catmull-rom-matrix',
  'curves-summary',
  'now-what',
  'speed-control',
  'non-uniform-parameterization',
  'arc-length-problem',
  'arc-length-table',
  'arc-length-lookup',
  'speed-pipeline',
  'constant-speed',
  'ease-in-out',
  'sine-ease',
  'sine-linear-ease',
  'parabolic-ease',
  'sine-vs-parabolic',
  'speed-curve-designer',
  'summary',
] as const;

const modules = import.meta.glob<{ default: Slide<ParamSpec> }>('./*.ts', { eager: true });

/** The slides that exist, in lecture order. */
export const slides: readonly Slide<ParamSpec>[] = ORDER.flatMap((id) => {
  const m = modules[`./${id}.ts`];
  return m ? [m.default] : [];
});

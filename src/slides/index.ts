import type { ParamSpec } from './kit/schema';
import type { Mount, Slide, SlideMeta } from './types';

/**
 * The lecture in order. Ids are fixed by the issues and deep-linked from course pages: never
 * rename one. Slide `<id>` is the folder `src/slides/<id>/`: `slide.ts` (its metadata, loaded with
 * the deck) and `mount.ts` (its demo, a chunk of its own, loaded when it is shown).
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
  'exercises',
] as const;

const metas = import.meta.glob<SlideMeta<ParamSpec>>('./*/slide.ts', { eager: true, import: 'default' });
const mounts = import.meta.glob<Mount<ParamSpec>>('./*/mount.ts', { import: 'default' });
// The formulas a demo shows, typeset at build time (scripts/prerender-formulas.mjs): fetched with
// the demo and registered by importing, so an embed needs KaTeX's stylesheet and not KaTeX.
const typeset = import.meta.glob('./*/typeset.formulas');

/** A slide of the registry: `load` fetches its demo once and keeps the promise. */
function withDemo(meta: SlideMeta<ParamSpec>, fetch: () => Promise<Mount<ParamSpec>>): Slide<ParamSpec> {
  let loading: Promise<Mount<ParamSpec>> | null = null;
  return Object.freeze({
    ...meta,
    load() {
      loading ??= fetch().catch((err: unknown) => {
        loading = null; // a failed fetch (offline, a new build) may succeed when asked again
        throw err;
      });
      return loading;
    },
  });
}

/** The slides that exist, in lecture order. */
export const slides: readonly Slide<ParamSpec>[] = ORDER.flatMap((id) => {
  const meta = metas[`./${id}/slide.ts`];
  const mount = mounts[`./${id}/mount.ts`];
  const formulas = typeset[`./${id}/typeset.formulas`];
  const demo =
    mount && formulas
      ? (): Promise<Mount<ParamSpec>> => Promise.all([mount(), formulas()]).then(([m]) => m)
      : mount;
  return meta && demo ? [withDemo(meta, demo)] : [];
});

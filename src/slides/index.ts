import type { ParamSpec } from './kit/schema';
import { currentLang, install, SOURCE_LANG } from '../i18n';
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

/**
 * The demos' words in each language but English (`<id>/demo-text.<lang>.ts`): fetched with the demo,
 * only for the language shown, so that English downloads no other language and another language
 * downloads only the words of the demos it opens.
 */
const demoTexts = import.meta.glob<object>('./*/demo-text.*.ts', { import: 'default' });

/** The translation of slide `id`'s demo words into the language shown, installed; nothing for English. */
function demoText(id: string): Promise<void> {
  const lang = currentLang();
  const file = lang === SOURCE_LANG ? undefined : demoTexts[`./${id}/demo-text.${lang}.ts`];
  return file ? file().then((tr) => install(`slides/${id}/demo-text`, tr)) : Promise.resolve();
}

/**
 * A slide of the registry: `load` fetches its demo once and keeps the promise. Its title and notes
 * stay getters onto its catalogue: they read the language shown whenever the deck reads them.
 */
function withDemo(meta: SlideMeta<ParamSpec>, fetch: () => Promise<Mount<ParamSpec>>): Slide<ParamSpec> {
  let loading: Promise<Mount<ParamSpec>> | null = null;
  const load = (): Promise<Mount<ParamSpec>> => {
    loading ??= fetch().catch((err: unknown) => {
      loading = null; // a failed fetch (offline, a new build) may succeed when asked again
      throw err;
    });
    return loading;
  };
  return Object.freeze(
    Object.defineProperties(
      { ...meta },
      {
        title: { get: () => meta.text.title, enumerable: true },
        notes: { get: () => meta.text.notes, enumerable: true },
        load: { value: load, enumerable: true },
      },
    ),
  ) as Slide<ParamSpec>;
}

/** The slides that exist, in lecture order. */
export const slides: readonly Slide<ParamSpec>[] = ORDER.flatMap((id) => {
  const meta = metas[`./${id}/slide.ts`];
  const mount = mounts[`./${id}/mount.ts`];
  const formulas = typeset[`./${id}/typeset.formulas`];
  const demo = mount
    ? (): Promise<Mount<ParamSpec>> => Promise.all([mount(), formulas?.(), demoText(id)]).then(([m]) => m)
    : undefined;
  return meta && demo ? [withDemo(meta, demo)] : [];
});

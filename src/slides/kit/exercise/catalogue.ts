import text from './text';
import type { ExerciseInfo } from './types';

/**
 * Every exercise of the deck, in lecture order: plain data (no math, loaded with the deck), for
 * the index slide (`#/exercises`) and the study view. Ids are permanent: results posted to a course
 * page carry them; their words are the catalogue `text.ts` beside this file. The tolerances named here are the ones the checks use (src/slides/exercises/*.ts).
 */
export const EXERCISES: readonly ExerciseInfo[] = (
  [
    ['continuity-c2', 'continuity'],
    ['lagrange-line', 'lagrange'],
    ['lagrange-degree', 'lagrange-wiggle'],
    ['hermite-through', 'hermite'],
    ['bezier-peak', 'bezier'],
    ['bezier-g1', 'bezier-composite'],
    ['catmull-rom-band', 'catmull-rom'],
    ['segment-length', 'arc-length-problem'],
    ['table-samples', 'arc-length-table'],
    ['lookup-half', 'arc-length-lookup'],
    ['peak-velocity', 'sine-linear-ease'],
    ['decel-twice', 'parabolic-ease'],
    ['ease-order', 'sine-vs-parabolic'],
  ] as const
).map(([id, slide]) =>
  Object.freeze({
    id,
    slide,
    get title() {
      return text[id].title;
    },
    get task() {
      return text[id].task;
    },
    get hint() {
      return text[id].hint;
    },
  }),
);

/** The catalogue entry of an id (throws on a typo, so a slide's hook fails its test, not a student). */
export function exerciseInfo(id: string): ExerciseInfo {
  const info = EXERCISES.find((e) => e.id === id);
  if (!info) throw new RangeError(`exerciseInfo: no exercise "${id}"`);
  return info;
}

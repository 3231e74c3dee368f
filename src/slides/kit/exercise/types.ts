/**
 * An exercise that checks itself: the student's state is (part of) the slide's params, and the
 * check is computed from it by src/math, with a tolerance stated in the task. Nothing here stores
 * an answer: a solution is computed from the state too, and must pass the same check.
 */

/** The event a checked attempt raises on the slide's root (the deck forwards it to a course page). */
export const RESULT_EVENT = 'keyframing:result';
/** The event's detail: which exercise, whether the check passed, the attempts so far. */
export interface ResultDetail {
  readonly exercise: string;
  readonly correct: boolean;
  readonly attempts: number;
}

/** What a check says: right or wrong, and why, in numbers the student can see on the slide. */
export interface Verdict {
  readonly correct: boolean;
  readonly why: string;
}

/** The logic of one exercise over the slide's values `V` (pure: unit-tested in Node). */
export interface ExerciseLogic<V> {
  /** The catalogue id (permanent: results sent to a course page carry it). */
  readonly id: string;
  /** Right or wrong for this state, and why. */
  check(v: V): Verdict;
  /** A state that passes, reached from `v` (the kit animates to it). */
  solution(v: V): Partial<V>;
  /** Points to mark on the slide's panel (a target), in its world coordinates. */
  marks?(v: V): readonly (readonly number[])[];
}

/** The catalogue entry: plain data, loaded with the deck (the index slide, the study view). */
export interface ExerciseInfo {
  /** Permanent id, e.g. `bezier-c1`. */
  readonly id: string;
  /** The slide it lives on (`#/<slide>`). */
  readonly slide: string;
  readonly title: string;
  /** What to do, with the tolerance the check uses. */
  readonly task: string;
  /** Shown after a wrong try. */
  readonly hint: string;
}

/** A number for a verdict: fixed decimals, no "-0". */
export function fmt(x: number, digits = 3): string {
  const s = x.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/** A verdict in one call: `verdict(false, 'why')`. */
export const verdict = (correct: boolean, why: string): Verdict => ({ correct, why });

/** The points of a slide's state as an exercise reads them (each a coordinate array). */
export type Pts = number[][];

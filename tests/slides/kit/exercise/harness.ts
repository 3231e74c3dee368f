import { expect } from 'vitest';
import { applyPatch, defaults } from '../../../../src/deck/state/values';
import type { ParamSpec, ParamValues } from '../../../../src/slides/kit/schema';
import type { ExerciseLogic } from '../../../../src/slides/kit/exercise/types';

/**
 * A state of a slide as the deck would hold it: the defaults with a patch applied the way the deck
 * applies a change (quantised to the field's step and clamped), so a check judges what a student
 * can really reach.
 */
export function stateOf<S extends ParamSpec>(
  spec: S,
  patch: Partial<ParamValues<S>> = {},
  from?: ParamValues<S>,
): ParamValues<S> {
  return applyPatch(spec, from ?? defaults(spec), patch);
}

/** The solution from `from`, applied as the kit does (through the deck's quantisation), passes. */
export function expectSolutionPasses<S extends ParamSpec>(
  spec: S,
  logic: ExerciseLogic<ParamValues<S>>,
  from: ParamValues<S>,
): void {
  const solved = stateOf(spec, logic.solution(from), from);
  const v = logic.check(solved);
  expect(v.correct, `${logic.id} solution: ${v.why}`).toBe(true);
}

/** The three cases every exercise has: a passing state passes, a failing one fails (both say why), the solution passes. */
export function expectExercise<S extends ParamSpec>(
  spec: S,
  logic: ExerciseLogic<ParamValues<S>>,
  pass: Partial<ParamValues<S>>,
  fails: readonly Partial<ParamValues<S>>[],
): void {
  const ok = logic.check(stateOf(spec, pass));
  expect(ok.correct, `${logic.id} passing state: ${ok.why}`).toBe(true);
  expect(ok.why).not.toMatch(/NaN|undefined|Infinity/);
  for (const f of fails) {
    const bad = logic.check(stateOf(spec, f));
    expect(bad.correct, `${logic.id} failing state ${JSON.stringify(f)}: ${bad.why}`).toBe(false);
    expect(bad.why.length).toBeGreaterThan(10);
    expect(bad.why).not.toMatch(/NaN|undefined/);
    expectSolutionPasses(spec, logic, stateOf(spec, f));
  }
  expectSolutionPasses(spec, logic, stateOf(spec));
}

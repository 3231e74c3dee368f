import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { resultMessage } from '../../../../src/deck/embed/report';
import { EXERCISES } from '../../../../src/slides/kit/exercise/catalogue';
import { ORDER, slides } from '../../../../src/slides/index';

/** Every ExerciseLogic the slides' exercise modules export, by id. */
const modules = import.meta.glob<Record<string, unknown>>('../../../../src/slides/*/exercise.ts', {
  eager: true,
});
const logic = new Map(
  Object.values(modules)
    .flatMap((m) => Object.values(m as Record<string, unknown>))
    .filter(
      (v): v is { id: string; check: unknown } =>
        !!v && typeof v === 'object' && 'check' in v && typeof (v as { id?: unknown }).id === 'string',
    )
    .map((v) => [v.id, v]),
);

/**
 * The catalogue against the slides: every exercise has its logic, lives on a slide that counts its
 * attempts in the permalink (`tries`) and builds it with the kit (which raises the result event
 * that `?embed&report=` forwards), and its result message passes the reporter's own check, so
 * every exercise, not only the one the browser test drives, reaches a course page.
 */
describe('the exercise catalogue', () => {
  it('has thirteen exercises in lecture order, each id once', () => {
    expect(EXERCISES.length).toBe(13);
    expect(new Set(EXERCISES.map((e) => e.id)).size).toBe(EXERCISES.length);
    const at = EXERCISES.map((e) => (ORDER as readonly string[]).indexOf(e.slide));
    expect(at.every((i) => i >= 0)).toBe(true);
    expect([...at].sort((a, b) => a - b)).toEqual(at);
  });

  it.each(EXERCISES.map((e) => [e.id, e] as const))(
    '%s: logic, a tries field, the kit on its slide, a result a course page receives',
    (id, e) => {
      expect(logic.has(id), `no ExerciseLogic with id ${id}`).toBe(true);
      const slide = slides.find((s) => s.id === e.slide)!;
      expect(slide.params).toHaveProperty('tries');
      expect((slide.params as Record<string, { kind: string }>).tries!.kind).toBe('int');
      expect(readFileSync(`src/slides/${e.slide}/mount.ts`, 'utf8')).toMatch(/\bexercise\(/);
      expect(resultMessage({ exercise: id, correct: true, attempts: 1 })).toEqual({
        type: 'keyframing:result',
        exercise: id,
        correct: true,
        attempts: 1,
      });
    },
  );
});

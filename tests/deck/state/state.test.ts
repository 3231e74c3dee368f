import { describe, expect, it } from 'vitest';
import { SlideState, type Source } from '../../../src/deck/state/state';
import { defaults } from '../../../src/deck/state/values';
import { choice, num, points } from '../../../src/slides/kit/schema';

const spec = {
  p: points(
    [
      [0, 0],
      [1, 1],
    ],
    { min: -2, max: 2, minLength: 2, maxLength: 2 },
  ),
  t1: num(0.3, 0, 1, 0.01),
  t2: num(0.7, 0, 1, 0.01, 't2', { atLeast: 't1' }),
  mode: choice('a', ['a', 'b'] as const),
};
const fresh = (): SlideState<typeof spec> => new SlideState(spec, defaults(spec));

describe('SlideState', () => {
  it('tells every listener of every change, with its source and whether it was committed', () => {
    const s = fresh();
    const heard: [number, Source, boolean][] = [];
    s.listen((v, source, commit) => heard.push([v.t1, source, commit]));
    s.set({ t1: 0.4 }, false);
    s.set({ t1: 0.5 }, true);
    s.replace({ ...s.values, t1: 0.6 }, 'url');
    s.reset();
    expect(heard).toEqual([
      [0.4, 'local', false],
      [0.5, 'local', true],
      [0.6, 'url', true],
      [0.3, 'reset', true],
    ]);
  });

  it('makes an undo step of each committed change, not of the moves of a drag', () => {
    const s = fresh();
    for (const x of [0.31, 0.32, 0.33]) s.set({ t1: x }, false); // a drag
    s.set({ t1: 0.34 }, true); // its end
    s.set({ mode: 'b' }, true);
    expect(s.canUndo).toBe(true);
    expect(s.undo()).toBe(true);
    expect(s.values).toMatchObject({ t1: 0.34, mode: 'a' });
    expect(s.undo()).toBe(true);
    expect(s.values.t1).toBe(0.3);
    expect(s.undo()).toBe(false);
    expect(s.isDefault).toBe(true);
  });

  it('makes no undo step for a commit that changes nothing', () => {
    const s = fresh();
    s.set({ t1: 0.3 }, true);
    expect(s.canUndo).toBe(false);
  });

  it('keeps at most UNDO_DEPTH steps', () => {
    const s = fresh();
    for (let i = 0; i < SlideState.UNDO_DEPTH + 20; i++) s.set({ t1: (i % 2) / 2 }, true);
    let n = 0;
    while (s.undo()) n++;
    expect(n).toBe(SlideState.UNDO_DEPTH);
  });

  it('quantises a local change and keeps the arrays it did not touch', () => {
    const s = fresh();
    const before = s.values.p;
    s.set({ t1: 0.123 }, false);
    expect(s.values.t1).toBe(0.12);
    expect(s.values.p).toBe(before);
  });

  it('validates an untrusted replacement field by field and ignores one that changes nothing', () => {
    const s = fresh();
    let calls = 0;
    s.listen(() => calls++);
    s.replace({ t1: 'x', t2: 0.9, p: [[5, 5]], mode: 'b' }, 'remote', true);
    expect(s.values).toEqual({ ...defaults(spec), t2: 0.9, mode: 'b' });
    s.replace({ t1: 'x', t2: 0.9, p: [[5, 5]], mode: 'b' }, 'remote', true);
    expect(calls).toBe(1);
    s.replace(null, 'remote', true);
    expect(s.isDefault).toBe(true);
  });

  it('keeps ordered knots ordered whoever moves them', () => {
    const s = fresh();
    s.set({ t1: 0.9 }, true);
    expect(s.values).toMatchObject({ t1: 0.9, t2: 0.9 });
    s.set({ t2: 0.2 }, true);
    expect(s.values).toMatchObject({ t1: 0.2, t2: 0.2 });
  });

  it('stops telling listeners after dispose', () => {
    const s = fresh();
    let calls = 0;
    s.listen(() => calls++);
    s.dispose();
    s.set({ t1: 0.5 }, true);
    expect(calls).toBe(0);
  });
});

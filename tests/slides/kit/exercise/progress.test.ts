import { afterEach, describe, expect, it } from 'vitest';
import { readProgress, recordProgress } from '../../../../src/slides/kit/exercise/progress';

/** A sessionStorage stand-in: a Map, or one that throws like a sandboxed frame's. */
function withStorage(storage: 'map' | 'throws' | 'getter-throws'): void {
  const data = new Map<string, string>();
  const store = {
    getItem: (k: string) => (storage === 'throws' ? thrower() : (data.get(k) ?? null)),
    setItem: (k: string, v: string) => (storage === 'throws' ? thrower() : void data.set(k, v)),
  };
  const win = {};
  Object.defineProperty(win, 'sessionStorage', {
    get: () => (storage === 'getter-throws' ? thrower() : store),
  });
  (globalThis as unknown as { window: unknown }).window = win;
}
function thrower(): never {
  throw new DOMException('denied', 'SecurityError');
}
afterEach(() => delete (globalThis as unknown as { window?: unknown }).window);

describe('exercise progress', () => {
  it('is kept in sessionStorage and merged per exercise', () => {
    withStorage('map');
    recordProgress('decel-twice', { attempts: 1, correct: false });
    recordProgress('decel-twice', { shown: true });
    recordProgress('bezier-g1', { attempts: 2, correct: true });
    expect(readProgress()).toEqual({
      'decel-twice': { attempts: 1, correct: false, shown: true },
      'bezier-g1': { attempts: 2, correct: true, shown: false },
    });
  });
  for (const mode of ['throws', 'getter-throws'] as const) {
    it(`lasts for the page where storage ${mode === 'throws' ? 'refuses' : 'cannot even be touched'} (a sandboxed frame)`, () => {
      withStorage(mode);
      expect(() => recordProgress('lookup-half', { attempts: 3, correct: true })).not.toThrow();
      expect(readProgress()['lookup-half']).toEqual({ attempts: 3, correct: true, shown: false });
    });
  }
  it('drops malformed stored entries and clamps attempts', () => {
    withStorage('map');
    (globalThis as unknown as { window: { sessionStorage: Storage } }).window.sessionStorage.setItem(
      'keyframing:exercises',
      JSON.stringify({ 'a-b': { attempts: 5000, correct: 'yes' }, 'Bad Id': { attempts: 1 }, c: null }),
    );
    expect(readProgress()).toEqual({ 'a-b': { attempts: 999, correct: false, shown: false } });
  });
});

import { RESULT_EVENT, type ResultDetail } from '../../slides/kit/exercise/types';
import { originParam } from '../url/origin-param';

/**
 * Results to the course page, opt-in: with `?embed&report=<origin>` each checked attempt of an
 * exercise is posted to the parent window as `{ type: 'keyframing:result', exercise, correct,
 * attempts }`, addressed to exactly that origin (the browser drops it if the parent is anything
 * else). Without the parameter, or with one that is not an http(s) origin, nothing is posted.
 */

/** The message a course page receives. */
export interface ResultMessage extends ResultDetail {
  readonly type: 'keyframing:result';
}

/**
 * The origin the query asks results to go to, or null: exactly one bare http(s) origin, by the
 * same rule as the embed's height (`origin-param.ts`), so results never go anywhere unintended.
 */
export function reportOrigin(search: string): string | null {
  return originParam(search, 'report');
}

/** A result event's detail, checked field by field (it crosses into another site's page). */
export function resultMessage(detail: unknown): ResultMessage | null {
  if (!detail || typeof detail !== 'object') return null;
  const d = detail as Partial<ResultDetail>;
  if (typeof d.exercise !== 'string' || !/^[a-z0-9-]{1,64}$/.test(d.exercise)) return null;
  if (typeof d.correct !== 'boolean') return null;
  if (!Number.isInteger(d.attempts) || d.attempts! < 1 || d.attempts! > 999) return null;
  return { type: 'keyframing:result', exercise: d.exercise, correct: d.correct, attempts: d.attempts! };
}

/**
 * In an embed with a valid `report` origin inside a frame, forward every result event to the
 * parent. Returns whether it listens (false: no parameter, a bad one, not embedded, no parent).
 */
export function installReporter(
  embed: boolean,
  search: string,
  target: Window | null = window.parent,
): boolean {
  const origin = reportOrigin(search);
  if (!embed || !origin || !target || target === window) return false;
  document.addEventListener(RESULT_EVENT, (e) => {
    const m = resultMessage((e as CustomEvent<unknown>).detail);
    if (m) target.postMessage(m, origin);
  });
  return true;
}

import { RESULT_EVENT, type ResultDetail } from '../slides/exercises/types';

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
 * The origin the query asks results to go to, or null. Only a bare origin counts: scheme, host and
 * optional port, http or https (`https://lms.example.edu`, a trailing slash tolerated); a path,
 * query, credentials, `*` or another scheme is refused, so results never go anywhere unintended.
 */
export function reportOrigin(search: string): string | null {
  let raw: string | null;
  try {
    raw = new URLSearchParams(search).get('report');
  } catch {
    return null;
  }
  if (!raw || raw.length > 300) return null;
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    return null;
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:') return null;
  if (url.username || url.password) return null;
  const origin = url.origin;
  return raw === origin || raw === `${origin}/` ? origin : null;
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
export function installReporter(embed: boolean, search: string, target: Window | null = window.parent): boolean {
  const origin = reportOrigin(search);
  if (!embed || !origin || !target || target === window) return false;
  document.addEventListener(RESULT_EVENT, (e) => {
    const m = resultMessage((e as CustomEvent<unknown>).detail);
    if (m) target.postMessage(m, origin);
  });
  return true;
}

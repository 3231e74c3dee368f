/**
 * Exercise progress for the session: sessionStorage where it exists. In a sandboxed frame without
 * allow-same-origin merely touching `sessionStorage` throws, and a private window may refuse
 * writes; then progress lasts for the page only (an in-memory copy), and nothing breaks.
 */

/** Where one exercise stands in this session. */
export interface Progress {
  /** Checked attempts. */
  readonly attempts: number;
  /** The last check passed. */
  readonly correct: boolean;
  /** The student asked for the solution. */
  readonly shown: boolean;
}

const KEY = 'keyframing:exercises';
let memory: Record<string, Progress> = {};

function storage(): Storage | null {
  try {
    return window.sessionStorage;
  } catch {
    return null;
  }
}

/** Everything recorded so far (untrusted text from storage: malformed entries are dropped). */
export function readProgress(): Record<string, Progress> {
  let raw: string | null;
  try {
    raw = storage()?.getItem(KEY) ?? null;
  } catch {
    raw = null;
  }
  if (raw === null) return { ...memory };
  try {
    const parsed: unknown = JSON.parse(raw);
    const out: Record<string, Progress> = {};
    if (parsed && typeof parsed === 'object') {
      for (const [id, v] of Object.entries(parsed as Record<string, unknown>)) {
        const p = v as Partial<Progress> | null;
        if (!/^[a-z0-9-]{1,64}$/.test(id) || !p || typeof p !== 'object') continue;
        const attempts = Number.isInteger(p.attempts) ? Math.min(999, Math.max(0, p.attempts!)) : 0;
        out[id] = { attempts, correct: p.correct === true, shown: p.shown === true };
      }
    }
    return out;
  } catch {
    return { ...memory };
  }
}

/** Record an exercise's standing (merged with what is there). */
export function recordProgress(id: string, p: Partial<Progress>): Progress {
  const all = readProgress();
  const next: Progress = { attempts: 0, correct: false, shown: false, ...all[id], ...p };
  all[id] = next;
  memory = all;
  try {
    storage()?.setItem(KEY, JSON.stringify(all));
  } catch {
    /* storage unavailable or full: the in-memory copy serves this page */
  }
  return next;
}

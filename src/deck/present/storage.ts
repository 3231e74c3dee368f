/**
 * localStorage that never throws: in a sandboxed iframe without allow-same-origin the origin is
 * opaque and merely touching `localStorage` raises a SecurityError.
 */
export function readStored(key: string): string | null {
  try {
    return window.localStorage.getItem(key);
  } catch {
    return null;
  }
}

export function writeStored(key: string, value: string): void {
  try {
    window.localStorage.setItem(key, value);
  } catch {
    /* storage unavailable: the preference lasts for this page only */
  }
}

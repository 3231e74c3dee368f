/** The system Chromium's path (CHROMIUM_PATH, /usr/bin/chromium, /usr/bin/chromium-browser), or null. */
export function findChromium(): string | null;

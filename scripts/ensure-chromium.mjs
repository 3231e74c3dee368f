#!/usr/bin/env node
// Browser tests use the system Chromium, never a downloaded one. Find it, or install Debian's
// package when we are root with apt-get (CI is), or stop with one line saying what to do.
import { execSync } from 'node:child_process';
import { existsSync } from 'node:fs';

export function findChromium() {
  const candidates = [process.env.CHROMIUM_PATH, '/usr/bin/chromium', '/usr/bin/chromium-browser'];
  return candidates.find((p) => p && existsSync(p)) ?? null;
}

const isMain = process.argv[1] && import.meta.url.endsWith(process.argv[1].split('/').pop());
if (isMain) {
  let found = findChromium();
  if (!found && process.env.CHROMIUM_PATH) {
    console.error(
      `CHROMIUM_PATH=${process.env.CHROMIUM_PATH} does not exist; unset it or point it at a Chromium binary.`,
    );
    process.exit(1);
  }
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!found && root && existsSync('/usr/bin/apt-get')) {
    console.log("No Chromium found: installing Debian's chromium package (apt-get)...");
    try {
      execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
        stdio: 'inherit',
        shell: '/bin/bash',
      });
    } catch {
      /* reported below */
    }
    found = findChromium();
  }
  if (!found) {
    console.error(
      'No Chromium found: install it (Debian: sudo apt-get install chromium) or set CHROMIUM_PATH to its binary.',
    );
    process.exit(1);
  }
  console.log(`Chromium: ${found}`);
}

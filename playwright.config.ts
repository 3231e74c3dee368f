import { defineConfig } from '@playwright/test';
import { findChromium } from './scripts/ensure-chromium.mjs';

const PORT = Number(process.env.DECK_PORT ?? 4179);

// The system Chromium with software WebGL (SwiftShader): no GPU and no browser download needed.
export const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--no-first-run',
  '--disable-sync',
  '--disable-quic',
];

export default defineConfig({
  testDir: 'tests/browser',
  testMatch: '**/*.spec.ts',
  // The sweep of every slide at seven screen sizes takes minutes: it runs with `npm run test:screens`,
  // not in the `npm test` every change waits for.
  testIgnore: process.env.SLOW_SWEEPS ? [] : ['**/any-screen.spec.ts'],
  fullyParallel: true,
  workers: 2,
  retries: 0,
  timeout: 60_000,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}/`,
    viewport: { width: 1280, height: 720 },
    // The deck's service worker (offline after one visit) would serve the demos from its cache and
    // fetch the whole build on every first visit; only offline.spec.ts lets it run.
    serviceWorkers: 'block',
    launchOptions: {
      executablePath: findChromium() ?? '/usr/bin/chromium',
      args: chromiumArgs,
    },
  },
  // The built site, as a course author would host it (Vite refuses a second dev server).
  webServer: {
    command: `npx vite preview --bypass-lock --port ${PORT} --strictPort --host 127.0.0.1`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    timeout: 60_000,
  },
});

import { defineConfig } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { fileProtocolBuild } from './scripts/file-build.mjs';
import { prerenderFormulas } from './scripts/prerender-formulas.mjs';
import { frameKey, KATEX_OPTIONS, liveNumbers, markedTex } from './src/scene/formula/live-numbers.ts';

// The slides' formulas typeset at build time (src/slides/*/typeset.formulas), for the deck and the file:// build.
const formulas = prerenderFormulas({ liveNumbers, markedTex, frameKey, options: KATEX_OPTIONS });

// base './': the static build works from any folder of any web server (and from a file share).
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 1200,
    // dist/.vite/manifest.json: which chunks and styles each slide's demo needs (the download budget test reads it)
    manifest: true,
    // The licence notices of what the build bundles (three.js, reveal.js, KaTeX), published with
    // the site: MIT asks that the notice travel with every copy (see CONTENT.md).
    license: { fileName: 'THIRD-PARTY-NOTICES.md' },
  },
  plugins: [
    formulas,
    fileProtocolBuild([formulas]),
    // Offline after one visit: a web app manifest and a Workbox service worker that precaches the
    // whole build (every slide's demo chunk, KaTeX's fonts), so a lecturer who opened the deck once
    // presents with the Wi-Fi down. Registered by src/deck/offline.ts (http(s) only, never inline:
    // the CSP keeps script-src 'self'); paths are relative, so it works from any folder.
    VitePWA({
      injectRegister: false,
      registerType: 'autoUpdate',
      manifest: {
        name: 'Keyframing by Interpolation',
        short_name: 'Keyframing',
        description:
          'An interactive lecture on keyframing by interpolation: splines, arc length and ease-in/ease-out.',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#f4f4f1',
        theme_color: '#0060a0',
        icons: [{ src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' }],
      },
      workbox: {
        globPatterns: ['**/*.{js,css,html,svg,woff2,woff,ttf,webmanifest,md}'],
        // dist/file/ is the classic build for file:// pages, which have no service worker.
        globIgnores: ['file/**'],
        // The deck's main chunk (three.js, reveal.js) is about 0.8 MB; leave room for it to grow.
        maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
        // ?embed, ?speaker, ?print-pdf are the precached index.html: its query words are ignored when
        // matching ('./' is index.html). No navigation fallback: a deck hosted at a site's root must
        // not answer for the course's other pages.
        ignoreURLParametersMatching: [/.*/],
        directoryIndex: 'index.html',
        navigateFallback: null,
        cleanupOutdatedCaches: true,
        // A new build takes over at once (the next load shows it), and the first visit's page is
        // controlled as soon as the cache is filled, so it works offline without a second load.
        clientsClaim: true,
        skipWaiting: true,
      },
    }),
  ],
  // The preview server answers as a course author's host should: a sandboxed frame has an opaque
  // origin, and its module scripts load as CORS requests (see SECURITY.md).
  preview: { strictPort: true, headers: { 'Access-Control-Allow-Origin': '*' } },
});

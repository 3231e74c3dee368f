import { defineConfig } from 'vite';
import { fileProtocolBuild } from './scripts/file-build.mjs';

// base './': the static build works from any folder of any web server (and from a file share).
export default defineConfig({
  base: './',
  plugins: [fileProtocolBuild()],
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
  // The preview server answers as a course author's host should: a sandboxed frame has an opaque
  // origin, and its module scripts load as CORS requests (see SECURITY.md).
  preview: { strictPort: true, headers: { 'Access-Control-Allow-Origin': '*' } },
});

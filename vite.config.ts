import { defineConfig } from 'vite';

// base './': the static build works from any folder of any web server (and from a file share).
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 1200,
  },
  preview: { strictPort: true },
});

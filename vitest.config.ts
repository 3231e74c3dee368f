import { defineConfig } from 'vitest/config';

// Unit tests run in Node; browser behaviour is tested by Playwright (tests/browser).
export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts'],
    exclude: ['tests/browser/**', 'node_modules/**'],
    environment: 'node',
    benchmark: { include: ['tests/**/*.bench.ts'] },
  },
});

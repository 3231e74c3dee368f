import { build } from 'vite';

/**
 * The deck from disk: Chromium and Firefox refuse module scripts on `file://` (a file has no
 * origin a module may be fetched from), so `dist/index.html` opened from a USB stick stayed blank.
 * After the site is built, this builds the deck a second time as one classic script
 * (`dist/file/deck.js`, every slide's demo and KaTeX's fonts inlined: no chunk to fetch) with its
 * stylesheet, and `public/file-boot.js` loads it when the page is a file. Same CSP: both are
 * files of the page's own folder, no inline script, no eval.
 */
/**
 * @param {import('vite').Plugin[]} plugins what the second build needs of the first's (the formulas typeset at build time)
 * @returns {import('vite').Plugin}
 */
export function fileProtocolBuild(plugins = []) {
  let outDir = 'dist';
  let nested = false;
  return {
    name: 'keyframing-file-protocol-build',
    apply: 'build',
    // The loader, a classic script of the page's folder (public/file-boot.js), last in the body.
    transformIndexHtml() {
      return [{ tag: 'script', attrs: { src: './file-boot.js' }, injectTo: 'body' }];
    },
    configResolved(c) {
      outDir = c.build.outDir;
      nested = c.build.lib !== false;
    },
    async closeBundle() {
      if (nested) return;
      await build({
        configFile: false,
        plugins,
        logLevel: 'warn',
        publicDir: false,
        base: './',
        build: {
          target: 'es2022',
          outDir: `${outDir}/file`,
          emptyOutDir: true,
          copyPublicDir: false,
          sourcemap: false,
          chunkSizeWarningLimit: 4000,
          assetsInlineLimit: 1e9, // fonts inside the stylesheet: nothing else to fetch from disk
          cssCodeSplit: false,
          lib: {
            entry: 'src/main.ts',
            formats: ['iife'],
            name: 'KeyframingDeck',
            fileName: () => 'deck.js',
            cssFileName: 'deck',
          },
        },
      });
    },
  };
}

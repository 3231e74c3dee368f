/**
 * Offline after one visit: register the service worker the build makes (vite-plugin-pwa with
 * Workbox, vite.config.ts), which precaches the whole deck, every slide's demo and KaTeX's fonts.
 * Only over http(s): a `file://` page has no service worker, and a sandboxed frame (an opaque
 * origin) is refused one; neither is an error the lecturer needs to see. The path is relative, so
 * the deck works offline from whatever folder it is hosted in.
 */
export function registerOffline(): void {
  if (!/^https?:$/.test(location.protocol)) return;
  let container: ServiceWorkerContainer | undefined;
  try {
    container = navigator.serviceWorker;
  } catch {
    return; // an opaque origin may throw on reading it
  }
  if (!container) return;
  const start = (): void => {
    container.register('./sw.js', { scope: './' }).catch(() => undefined);
  };
  // After the page has loaded: the worker's precache download must not compete with the first slide.
  if (document.readyState === 'complete') start();
  else window.addEventListener('load', start, { once: true });
}

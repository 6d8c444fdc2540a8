/**
 * Registers the service worker (dist/sw.js, written by the build: vite.config.ts) that caches the built app, so that
 * a reload with the network off still draws the curve. Only the production build registers it: in development
 * it would serve stale modules. Its URL and scope are relative, so it works from any sub-path.
 */
export function registerServiceWorker(win: Window): void {
  if (!import.meta.env.PROD || !win.isSecureContext || !('serviceWorker' in win.navigator)) return;
  const register = (): void => {
    // A refusal (a frame whose browser blocks third-party storage, a private window) leaves the app online-only.
    win.navigator.serviceWorker.register('./sw.js', { scope: './' }).catch(() => {});
  };
  // After the page has loaded: the first visit's own requests come first.
  if (win.document.readyState === 'complete') register();
  else win.addEventListener('load', register, { once: true });
}

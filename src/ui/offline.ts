/**
 * Registers the service worker (dist/sw.js, written by the build: vite.config.ts) that caches the built app, so that
 * a reload with the network off still draws the curve. Only the production build registers it: in development
 * it would serve stale modules. Its URL and scope are relative, so it works from any sub-path. `onUpdate` hears
 * when a newer build has been installed while this page is open.
 */
export function registerServiceWorker(win: Window, onUpdate: () => void = () => {}): void {
  if (!import.meta.env.PROD || !win.isSecureContext || !('serviceWorker' in win.navigator)) return;
  // A new build's worker taking over a page that an older one served: this tab keeps its build (the old cache is
  // kept for its lazy chunks), and the user is offered the reload.
  const hadController = win.navigator.serviceWorker.controller !== null;
  win.navigator.serviceWorker.addEventListener('controllerchange', () => {
    if (hadController) onUpdate();
  });
  const register = (): void => {
    // A refusal (a frame whose browser blocks third-party storage, a private window) leaves the app online-only.
    win.navigator.serviceWorker.register('./sw.js', { scope: './' }).catch(() => {});
  };
  // After the page has loaded: the first visit's own requests come first.
  if (win.document.readyState === 'complete') register();
  else win.addEventListener('load', register, { once: true });
}

/**
 * Registers the service worker (dist/sw.js, written by the build: vite.config.ts) that caches the built app, so that
 * a reload with the network off still draws the curve. Only the production build registers it: in development
 * it would serve stale modules. Its URL and scope are relative, so it works from any sub-path. `onUpdate` hears
 * when a newer build has been installed while this page is open.
 */
export function registerServiceWorker(win: Window, onUpdate: () => void = () => {}): void {
  if (!import.meta.env.PROD || !win.isSecureContext || !('serviceWorker' in win.navigator)) return;
  const workers = win.navigator.serviceWorker;
  // A new build's worker taking over a page that an older one served: this tab keeps its build (the old cache is
  // kept for its lazy chunks), and the user is offered the reload. The first visit's worker claiming the page is
  // not a new build.
  let controlled = workers.controller !== null;
  workers.addEventListener('controllerchange', () => {
    if (controlled) onUpdate();
    controlled = true;
  });
  const register = (): void => {
    // A refusal (a frame whose browser blocks third-party storage, a private window) leaves the app online-only.
    workers.register('./sw.js', { scope: './' }).then(
      (registration) => checkForDeploys(win, registration),
      () => {},
    );
  };
  // After the page has loaded: the first visit's own requests come first.
  if (win.document.readyState === 'complete') register();
  else win.addEventListener('load', register, { once: true });
}

/** How often an open tab asks whether a new build was deployed: a lecture's tab may stay open for hours. */
const CHECK_MS = 10 * 60 * 1000;

/** The browser checks sw.js only on navigation; a tab left open asks when it comes back into view, and now and then. */
function checkForDeploys(win: Window, registration: ServiceWorkerRegistration): void {
  const check = (): void => {
    if (win.navigator.onLine) registration.update().catch(() => {});
  };
  win.document.addEventListener('visibilitychange', () => {
    if (win.document.visibilityState === 'visible') check();
  });
  win.addEventListener('online', check);
  win.setInterval(check, CHECK_MS);
}

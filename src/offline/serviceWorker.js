// The service worker: keeps the built app in the Cache Storage, so that it reloads with the network off.
// vite.config.ts writes it to dist/sw.js at build time, with VERSION and PRECACHE filled in from the built files.
// It works from any sub-path: every URL is resolved against its own scope (the folder sw.js is served from).

const VERSION = '__RIPPLET_VERSION__';
/** Every built file, relative to the scope; './' is the page itself. */
const PRECACHE = ['./'];
/** How long a page request may wait for the network before the cached page is shown. */
const NETWORK_WAIT_MS = 4000;

const scope = self.registration.scope;
// Two copies of the app on one origin (at two sub-paths) share the Cache Storage: each names its caches by scope.
const PREFIX = `ripplet ${scope} `;
const CACHE = PREFIX + VERSION;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      .then((cache) => cache.addAll(PRECACHE.map((path) => new Request(new URL(path, scope), { cache: 'reload' }))))
      .then(() => self.skipWaiting()),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((keys) => Promise.all(keys.filter((key) => key.startsWith(PREFIX) && key !== CACHE).map((key) => caches.delete(key))))
      .then(() => self.clients.claim()),
  );
});

/** The network's answer, or a rejection once NETWORK_WAIT_MS have passed without one. */
function fetchWithin(request) {
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('the network is too slow')), NETWORK_WAIT_MS);
    fetch(request).then(
      (response) => {
        clearTimeout(timer);
        resolve(response);
      },
      (error) => {
        clearTimeout(timer);
        reject(error);
      },
    );
  });
}

/** The page: from the network when it answers (a new version is seen at once), else the cached one. */
async function page(request) {
  try {
    const response = await fetchWithin(request);
    if (response.ok) {
      const cache = await caches.open(CACHE);
      await cache.put(new URL('./', scope), response.clone());
    }
    return response;
  } catch (error) {
    const cached = (await caches.match(request, { ignoreSearch: true, cacheName: CACHE })) ?? (await caches.match(new URL('./', scope), { cacheName: CACHE }));
    if (cached !== undefined) return cached;
    throw error;
  }
}

/** A built file: its name holds its content's hash, so the cached copy is always right. */
async function asset(request) {
  const cached = await caches.match(request, { cacheName: CACHE });
  return cached ?? fetch(request);
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || !request.url.startsWith(scope)) return;
  event.respondWith(request.mode === 'navigate' ? page(request) : asset(request));
});

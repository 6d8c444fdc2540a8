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

/** A marker in each cache: when its build was installed, so that activate knows the newest old one. */
const INSTALLED = new URL('./__ripplet-installed', scope);

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches
      .open(CACHE)
      .then(async (cache) => {
        await cache.addAll(PRECACHE.map((path) => new Request(new URL(path, scope), { cache: 'reload' })));
        // Written last: a cache without the marker was never complete, and is never served from.
        await cache.put(INSTALLED, new Response(String(Date.now())));
      })
      .then(() => self.skipWaiting()),
  );
});

/** When a cache's build was installed, or null when its install never finished. */
async function installedAt(key) {
  const marker = await (await caches.open(key)).match(INSTALLED);
  return marker === undefined ? null : Number(await marker.text());
}

// The build before this one is kept: a tab still open on it loads its own lazy chunks until it reloads.
self.addEventListener('activate', (event) => {
  event.waitUntil(
    (async () => {
      const others = (await caches.keys()).filter((key) => key.startsWith(PREFIX) && key !== CACHE);
      const dated = await Promise.all(others.map(async (key) => ({ key, at: await installedAt(key) })));
      const previous = dated.filter((entry) => entry.at !== null).sort((a, b) => b.at - a.at)[0];
      await Promise.all(dated.filter((entry) => entry !== previous).map((entry) => caches.delete(entry.key)));
      await self.clients.claim();
    })(),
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

/**
 * The page: from the network when it answers (a new version is seen at once), else this build's own cached page.
 * A page from the network is never cached here: it may belong to a newer build whose files this cache lacks, and
 * offline it would load none of them. Its own worker caches it with them.
 */
async function page(request) {
  try {
    return await fetchWithin(request);
  } catch (error) {
    const cached = (await caches.match(request, { ignoreSearch: true, cacheName: CACHE })) ?? (await caches.match(new URL('./', scope), { cacheName: CACHE }));
    if (cached !== undefined) return cached;
    throw error;
  }
}

/** A built file: its name holds its content's hash, so a cached copy, of this build or the one before, is right. */
async function asset(request) {
  const cached = (await caches.match(request, { cacheName: CACHE })) ?? (await previousMatch(request));
  return cached ?? fetch(request);
}

/** The file in the build kept from before, for a tab opened on it. */
async function previousMatch(request) {
  for (const key of await caches.keys()) {
    if (!key.startsWith(PREFIX) || key === CACHE) continue;
    const cached = await caches.match(request, { cacheName: key });
    if (cached !== undefined) return cached;
  }
  return undefined;
}

self.addEventListener('fetch', (event) => {
  const { request } = event;
  if (request.method !== 'GET' || !request.url.startsWith(scope)) return;
  event.respondWith(request.mode === 'navigate' ? page(request) : asset(request));
});

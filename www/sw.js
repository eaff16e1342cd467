// servodyn's service worker (template). scripts/build-sw.mjs writes www/dist/sw.js from this
// file, replacing the marker line below with `VERSION` (a hash of every built file) and `FILES`
// (every file of www/dist, relative to this worker). A new deployment therefore changes sw.js,
// the browser installs the new worker beside the old one, and the page shows an update notice;
// the new worker takes over when the page asks (message "skip-waiting").
//
// Strategy: precache everything at install, answer cache-first, fall back to the network (and
// for a page that is not cached while offline, to the cached index.html). Query strings are
// ignored when matching (embed.html?model=lpm is embed.html). Only GETs under this worker's
// scope are handled; URLs are relative to the scope, so any sub-path works.
/* global self, caches, VERSION, FILES */

/* servodyn:precache */

const CACHE = `servodyn-${VERSION}`;
const scope = self.registration.scope;

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then(async (cache) => {
      await cache.addAll(FILES.map((file) => new URL(file, scope).href));
      // The folder itself ("…/dist/") is the same page as index.html.
      const index = await cache.match(new URL('index.html', scope).href);
      if (index) await cache.put(scope, index);
    }),
  );
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    (async () => {
      const names = await caches.keys();
      await Promise.all(names.filter((n) => n.startsWith('servodyn-') && n !== CACHE).map((n) => caches.delete(n)));
      await self.clients.claim();
    })(),
  );
});

self.addEventListener('message', (event) => {
  if (event.data === 'skip-waiting') self.skipWaiting();
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET' || !request.url.startsWith(scope)) return;
  event.respondWith(
    (async () => {
      const cache = await caches.open(CACHE);
      const hit = await cache.match(request, { ignoreSearch: true });
      if (hit) return hit;
      try {
        return await fetch(request);
      } catch (err) {
        if (request.mode === 'navigate') {
          const index = await cache.match(new URL('index.html', scope).href);
          if (index) return index;
        }
        throw err;
      }
    })(),
  );
});

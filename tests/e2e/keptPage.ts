import type { Browser, BrowserContext, BrowserContextOptions, CDPSession, Page } from '@playwright/test';

/**
 * Each worker keeps its page from one test to the next. A new context and page cost a test about half a second of
 * the machine's CPU (the browser's context, a renderer's start, the app's scripts compiled again): a third of the
 * e2e suite. A page is kept only while a test leaves nothing behind that the next one could see:
 * - a test that touches anything a reload does not undo (routes, init scripts, permissions, a clock, emulated
 *   media, a CDP session, a second page, a listener, another site) makes it spoiled, and it is closed;
 * - after a failed test it is closed too, and a retry has a context of its own (with its trace);
 * - between tests the page goes to about:blank, its size comes back, and every origin it saw loses all its storage.
 * keptPage.spec.ts checks that nothing leaks.
 */
export interface Kept {
  readonly key: string;
  readonly context: BrowserContext;
  readonly page: Page;
  readonly options: BrowserContextOptions;
  readonly origins: Set<string>;
  readonly listening: ReadonlyMap<Listened, ReadonlyMap<string | symbol, number>>;
  readonly cdp: CDPSession;
  spoiled: boolean;
}

const PAGE_CHANGES = [
  'route', 'routeFromHAR', 'routeWebSocket', 'addInitScript', 'exposeFunction', 'exposeBinding', 'addLocatorHandler',
  'setExtraHTTPHeaders', 'emulateMedia', 'clock', 'setDefaultTimeout', 'setDefaultNavigationTimeout', 'coverage',
  'requestGC', 'pause',
];
const CONTEXT_CHANGES = [
  'route', 'routeFromHAR', 'routeWebSocket', 'addInitScript', 'exposeFunction', 'exposeBinding', 'grantPermissions',
  'clearPermissions', 'setGeolocation', 'setOffline', 'setExtraHTTPHeaders', 'setHTTPCredentials', 'newPage',
  'addCookies', 'clock', 'setDefaultTimeout', 'setDefaultNavigationTimeout', 'newCDPSession',
  'backgroundPages', 'serviceWorkers',
];

/** Page and BrowserContext are event emitters at run time, though their types do not say so. */
interface Listened {
  eventNames(): (string | symbol)[];
  listenerCount(name: string | symbol): number;
}
const emitter = (target: Page | BrowserContext): Listened => target as unknown as Listened;

function listeners(target: Listened): Map<string | symbol, number> {
  return new Map(target.eventNames().map((name) => [name, target.listenerCount(name)]));
}

function sameListeners(target: Listened, before: ReadonlyMap<string | symbol, number>): boolean {
  const now = listeners(target);
  return [...new Set([...now.keys(), ...before.keys()])].every((name) => now.get(name) === before.get(name));
}

/** Makes every use of these members of `target` mark the kept page spoiled. */
function watch(target: object, members: readonly string[], kept: { spoiled: boolean }): void {
  for (const member of members) {
    const value: unknown = Reflect.get(target, member);
    Object.defineProperty(target, member, {
      configurable: true,
      get() {
        kept.spoiled = true;
        return typeof value === 'function' ? value.bind(target) : value;
      },
    });
  }
}

export async function keepNew(browser: Browser, key: string, options: BrowserContextOptions): Promise<Kept> {
  const context = await browser.newContext(options);
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  const origins = new Set<string>();
  page.on('framenavigated', (frame) => {
    const origin = new URL(frame.url()).origin;
    if (origin !== 'null') origins.add(origin);
  });
  const listening = new Map<Listened, ReadonlyMap<string | symbol, number>>([page, context].map((target) => [emitter(target), listeners(emitter(target))]));
  const kept: Kept = { key, context, page, options, cdp, origins, listening, spoiled: false };
  watch(page, PAGE_CHANGES, kept);
  watch(context, CONTEXT_CHANGES, kept);
  return kept;
}

/** Whether the test left the page as a reload and a storage wipe can make it new again. */
export function reusable(kept: Kept, baseURL: string | undefined): boolean {
  if (kept.spoiled || kept.page.isClosed() || kept.context.pages().length !== 1) return false;
  const home = baseURL === undefined ? undefined : new URL(baseURL).origin;
  if ([...kept.origins].some((origin) => origin !== home)) return false;
  return [...kept.listening].every(([target, before]) => sameListeners(target, before));
}

/** Makes the kept page as a new one would be: blank, at its first size, with no storage anywhere it went. */
export async function refresh(kept: Kept): Promise<void> {
  const { page, cdp, options } = kept;
  await page.mouse.move(-1, -1);
  await page.goto('about:blank');
  const size = options.viewport;
  const now = page.viewportSize();
  if (size && (now?.width !== size.width || now.height !== size.height)) await page.setViewportSize(size);
  for (const origin of kept.origins) await cdp.send('Storage.clearDataForOrigin', { origin, storageTypes: 'all' });
  kept.origins.clear();
}

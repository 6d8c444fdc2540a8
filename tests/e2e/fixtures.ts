import { test as base, expect as baseExpect, type Browser, type BrowserContext, type BrowserContextOptions, type ConsoleMessage, type TestInfo } from '@playwright/test';
import { keepNew, refresh, reusable, type Kept } from './keptPage';

let kept: Kept | undefined;

/** Playwright's own fixture, the options this test's context is made with (test.use and the config's). */
interface ContextArgs {
  readonly browser: Browser;
  readonly baseURL: string | undefined;
  readonly _combinedContextOptions: BrowserContextOptions;
}
type ContextFixture = (args: ContextArgs, use: (context: BrowserContext) => Promise<void>, testInfo: TestInfo) => Promise<void>;

/** The worker's kept page's context (keptPage.ts), unless the test must have one of its own. */
const context: ContextFixture = async ({ browser, baseURL, _combinedContextOptions: options }, use, testInfo) => {
  if (testInfo.retry > 0 || options.serviceWorkers === 'allow') {
    const own = await browser.newContext(options);
    await use(own);
    await own.close();
    return;
  }
  const key = JSON.stringify(options);
  if (kept?.key !== key) {
    await kept?.context.close();
    kept = await keepNew(browser, key, options);
  }
  await use(kept.context);
  const passed = testInfo.status === testInfo.expectedStatus;
  if (passed && reusable(kept, baseURL) && (await refresh(kept).then(() => true, () => false))) return;
  await kept.context.close();
  kept = undefined;
};

/**
 * Every spec imports `test` from here: it records the page's console errors and uncaught
 * exceptions, and fails the test if there were any.
 */
export const test = base.extend<{ pageProblems: string[] }>({
  context: context as unknown as Parameters<typeof base.extend>[0]['context'],
  page: async ({ context }, use) => {
    await use(kept?.context === context ? kept.page : await context.newPage());
  },
  pageProblems: [
    async ({ page }, use) => {
      const problems: string[] = [];
      const onConsole = (message: ConsoleMessage): void => {
        if (message.type() === 'error') problems.push(`console error: ${message.text()} (${message.location().url})`);
      };
      const onError = (error: Error): void => void problems.push(`page error: ${error.message}`);
      page.on('console', onConsole);
      page.on('pageerror', onError);
      await use(problems);
      page.off('console', onConsole);
      page.off('pageerror', onError);
      expect(problems, 'the page logged errors').toEqual([]);
    },
    { auto: true },
  ],
});

/**
 * expect.poll's own back-off (100, 250, 500, 1000 ms, then every second) adds up to a second to each poll of
 * state that is ready in a frame or two; these are what the specs poll (the page's state, the DOM), and cheap to read.
 */
export const POLL_INTERVALS = [16, 50, 100];

type PollOptions = Exclude<Parameters<typeof baseExpect.poll>[1], string | undefined>;

/** Playwright's expect, whose poll() probes at POLL_INTERVALS unless a spec gives its own. */
export const expect = new Proxy(baseExpect, {
  get(target, property, receiver) {
    if (property !== 'poll') return Reflect.get(target, property, receiver);
    const poll: typeof baseExpect.poll = (actual, messageOrOptions) => {
      const options: PollOptions = typeof messageOrOptions === 'string' ? { message: messageOrOptions } : { ...messageOrOptions };
      return target.poll(actual, { intervals: POLL_INTERVALS, ...options });
    };
    return poll;
  },
});

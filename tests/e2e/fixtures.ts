import { test as base, expect as baseExpect } from '@playwright/test';

/**
 * Every spec imports `test` from here: it records the page's console errors and uncaught
 * exceptions, and fails the test if there were any.
 */
export const test = base.extend<{ pageProblems: string[] }>({
  pageProblems: [
    async ({ page }, use) => {
      const problems: string[] = [];
      page.on('console', (message) => {
        if (message.type() === 'error') problems.push(`console error: ${message.text()} (${message.location().url})`);
      });
      page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
      await use(problems);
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

import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH } from './app';
import { iframe, startHostSite, type HostSite } from './hostPage';

// The host page of another origin records every message it hears; the first <iframe> is the embed.
const LISTENER = "<script>window.replies = []; addEventListener('message', (e) => replies.push({ origin: e.origin, data: e.data }));</script>";
const SIBLING = '<iframe srcdoc="<p>Another frame of the host page</p>" title="Sibling" width="200" height="60"></iframe>';

type Reply = { origin: string; data: Record<string, unknown> & { type: string } };
const replies = (page: Page): Promise<Reply[]> => page.evaluate(() => (window as unknown as { replies: Reply[] }).replies);
const post = (page: Page, message: unknown): Promise<void> =>
  page.evaluate((m) => document.querySelector('iframe')!.contentWindow!.postMessage(m, '*'), message);
/** The reply with this id, once it has come. */
async function replyTo(page: Page, id: string): Promise<Reply['data']> {
  await expect.poll(async () => (await replies(page)).some((r) => r.data.id === id)).toBe(true);
  return (await replies(page)).find((r) => r.data.id === id)!.data;
}

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  host = await startHostSite(baseURL!);
});
test.afterAll(() => host.close());

test('a host page on another origin drives the embed: ready, get, set as one undo step, changed and error', async ({ page, baseURL }) => {
  const frame = await host.open(page, LISTENER + iframe(`${baseURL}${DEFAULT_HASH}&embed=1&origin=${host.origin}`));
  const handles = frame.locator('svg[aria-label="Curve editor"] .handle');
  const curve = frame.locator('svg[aria-label="Curve editor"] path.curve');
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type)).toContain('ripplet:ready');
  const ready = (await replies(page)).find((r) => r.data.type === 'ripplet:ready')!;
  expect(ready.data.version).toBe(1);
  expect(ready.origin).toBe(new URL(baseURL!).origin);

  await post(page, { type: 'ripplet:get', id: 'get' });
  const state = await replyTo(page, 'get');
  expect(state).toMatchObject({ type: 'ripplet:state', version: 1, design: { scheme: 'pitolli', h: 0.5, N: 2, M: 3, closed: true }, view: { figure: null, embed: true } });
  expect(state.link).toMatch(/^#family=pitolli&h=0\.5&N=2&M=3/);
  await expect(handles).toHaveCount(5);
  const before = await curve.getAttribute('d');

  const square = [[0, 0], [2, 0], [2, 2], [0, 2]];
  await post(page, { type: 'ripplet:set', id: 'set', design: { scheme: 'bspline', N: 3, M: 2, points: square } });
  expect(await replyTo(page, 'set')).toMatchObject({ type: 'ripplet:state', design: { scheme: 'bspline', N: 3, M: 2, points: square } });
  await expect(handles).toHaveCount(4);
  await expect(curve).not.toHaveAttribute('d', before!);
  await expect.poll(async () => (await replies(page)).filter((r) => r.data.type === 'ripplet:changed').map((r) => (r.data.design as { scheme: string }).scheme)).toEqual(['bspline']);

  // One undo step puts back the whole design the message replaced, and the host hears of it.
  await frame.locator('svg[aria-label="Curve editor"]').click({ position: { x: 5, y: 5 } });
  await frame.locator('body').press('Control+z');
  await expect(handles).toHaveCount(5);
  await expect.poll(async () => (await replies(page)).filter((r) => r.data.type === 'ripplet:changed').map((r) => (r.data.design as { scheme: string }).scheme)).toEqual(['bspline', 'pitolli']);

  // What a link refuses, a message is refused for, in the same words; nothing changes and nothing breaks.
  await post(page, { type: 'ripplet:set', id: 'bad', design: { h: 9 } });
  expect(await replyTo(page, 'bad')).toMatchObject({ type: 'ripplet:error', request: 'ripplet:set', reason: expect.stringContaining('h must be') });
  await post(page, { type: 'ripplet:fly', id: 'fly' });
  expect((await replyTo(page, 'fly')).reason).toContain('unknown message type');
  await post(page, { type: 'ripplet:set', id: 'pts', design: { points: 'x' } });
  expect((await replyTo(page, 'pts')).type).toBe('ripplet:error');
  await post(page, { type: 'ripplet:get', id: 'still' });
  expect(await replyTo(page, 'still')).toMatchObject({ design: { scheme: 'pitolli', h: 0.5 } });
  await expect(handles).toHaveCount(5);
  // Every reply went to the host's own origin, from the embed's.
  expect(new Set((await replies(page)).map((r) => r.origin))).toEqual(new Set([new URL(baseURL!).origin]));
});

test('a message from another window of the host is ignored, and an origin the link does not allow is refused', async ({ page, baseURL }) => {
  const frame = await host.open(page, LISTENER + iframe(`${baseURL}${DEFAULT_HASH}&embed=1`) + SIBLING);
  await expect.poll(async () => (await replies(page)).map((r) => r.data.type)).toContain('ripplet:ready');
  const sibling = page.frames().find((f) => f.url() === 'about:srcdoc')!;
  await sibling.evaluate(() => {
    const embed = parent.frames[0]!;
    embed.postMessage({ type: 'ripplet:set', id: 'sibling', design: { h: 0.25 } }, '*');
    embed.postMessage({ type: 'ripplet:get', id: 'sibling-get' }, '*');
  });
  // The parent's own get, sent after the sibling's, is answered with the design as it was.
  await post(page, { type: 'ripplet:get', id: 'parent' });
  expect(await replyTo(page, 'parent')).toMatchObject({ design: { h: 0.5 } });
  expect((await replies(page)).filter((r) => String(r.data.id).startsWith('sibling'))).toEqual([]);
  await expect(frame.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.5');

  // The same host, framing an embed whose link allows only https://course.example.
  const restricted = await host.open(page, LISTENER + iframe(`${baseURL}${DEFAULT_HASH}&embed=1&origin=https://course.example`));
  // No ready comes to say when the embed listens: the message is sent again until it is answered.
  await expect.poll(async () => {
    await post(page, { type: 'ripplet:set', id: 'foreign', design: { h: 0.25 } });
    return (await replies(page)).length;
  }).toBeGreaterThan(0);
  expect(await replyTo(page, 'foreign')).toMatchObject({ type: 'ripplet:error', reason: expect.stringContaining('not accepted') });
  await expect(restricted.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.5');
  // Its ready went to https://course.example only: this host never heard it.
  expect(new Set((await replies(page)).map((r) => r.data.type))).toEqual(new Set(['ripplet:error']));
});

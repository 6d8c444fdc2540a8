import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';
import { startHostSite, type HostSite } from './hostPage';
import { TOUCH_DEVICES, touchGesture } from './touch';

/*
 * A course page of another origin with two <ripplet-editor> elements loaded from the app's sub-path as one module
 * script. The page's own style sheet unsets every property of every element, and its CSP allows no inline script
 * or style at all: the elements must draw anyway, each its own design.
 */

const SQUARE = '0,0;2,0;2,2;0,2';
const PENTAGON = '0,0;1,0;0.5,0.6667;1,1;0,1';
// The host's script, a file of its own: every change event, and every CSP violation, by element.
const HOST_JS = `window.changes = []; window.violations = [];
addEventListener('securitypolicyviolation', (e) => violations.push(e.violatedDirective + ' ' + e.blockedURI));
for (const el of document.querySelectorAll('ripplet-editor')) el.addEventListener('change', (e) => changes.push({ id: el.id, detail: e.detail }));`;
const HOST_CSS = '* { all: unset } .panel, .handle { background: rgb(1, 2, 3) }';

const body = (appURL: string) => `<h1>Week 3: subdivision</h1>
<ripplet-editor id="a" scheme="pitolli" h="0.5" n="2" m="3" points="${PENTAGON}" closed controls="h"></ripplet-editor>
<p class="panel">Between the two figures</p>
<ripplet-editor id="b" scheme="bspline" n="3" m="2" points="${SQUARE}" closed="false"></ripplet-editor>
<script src="/host.js"></script>
<script type="module" src="${appURL}element.js"></script>`;

const head = (appOrigin: string) => `<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'self' ${appOrigin}; style-src 'self'; connect-src 'self' ${appOrigin}; img-src data: blob:">
<link rel="stylesheet" href="/host.css">`;

interface Change { id: string; detail: { design: Record<string, unknown> } }
const changes = (page: Page): Promise<Change[]> => page.evaluate(() => (window as unknown as { changes: Change[] }).changes);
const editorOf = (page: Page, id: string): Locator => page.locator(`#${id} svg[aria-label="Curve editor"]`);
/** The points the curve path draws: the coordinate pairs of its d. */
async function curvePoints(page: Page, id: string): Promise<number> {
  const d = (await editorOf(page, id).locator('path.curve').getAttribute('d')) ?? '';
  return (d.match(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g) ?? []).length / 2;
}

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  host = await startHostSite(baseURL!, {
    '/host.js': { type: 'text/javascript', text: HOST_JS },
    '/host.css': { type: 'text/css', text: HOST_CSS },
  });
});
test.afterAll(() => host.close());

async function openHost(page: Page, baseURL: string): Promise<void> {
  await host.open(page, body(baseURL), { head: head(new URL(baseURL).origin) });
  for (const id of ['a', 'b']) await expect(editorOf(page, id).locator('path.curve')).toHaveAttribute('d', /^M/);
}

test('two <ripplet-editor> elements on a foreign page with * { all: unset } and a strict CSP draw their own designs and report changes', async ({ page, baseURL }) => {
  await openHost(page, baseURL!);
  // Each draws its own curve, dense, and its own handles, on a box of real size.
  await expect(editorOf(page, 'a').locator('.handle')).toHaveCount(5);
  await expect(editorOf(page, 'b').locator('.handle')).toHaveCount(4);
  expect(await curvePoints(page, 'a')).toBeGreaterThan(100);
  expect(await curvePoints(page, 'b')).toBeGreaterThan(30);
  for (const id of ['a', 'b']) {
    const box = (await editorOf(page, id).boundingBox())!;
    expect(box.width, `${id}'s editor has a width`).toBeGreaterThan(200);
    expect(box.height, `${id}'s editor has a height`).toBeGreaterThan(150);
    const handle = (await editorOf(page, id).locator('.handle').first().boundingBox())!;
    expect(handle.width).toBeGreaterThan(4);
  }
  // controls="h": the first shows the h slider and no other; the second all of its own.
  await expect(page.locator('#a').getByRole('slider', { name: 'h', exact: true })).toBeVisible();
  await expect(page.locator('#a').getByRole('slider', { name: 'N', exact: true })).toBeHidden();
  await expect(page.locator('#b').getByRole('slider', { name: 'N', exact: true })).toBeVisible();
  // The element's styles stay inside: the host's .panel keeps the host's own look.
  expect(await page.locator('p.panel').evaluate((p) => getComputedStyle(p).backgroundColor)).toBe('rgb(1, 2, 3)');

  // An attribute set by the host is applied to its element alone, reflected in its properties, and reported.
  const before = await editorOf(page, 'b').locator('path.curve').getAttribute('d');
  await page.locator('#a').evaluate((el) => el.setAttribute('h', '0.25'));
  await expect(page.locator('#a').getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.25');
  await expect.poll(async () => (await changes(page)).map((c) => [c.id, c.detail.design.h])).toEqual([['a', 0.25]]);
  expect(await page.locator('#a').evaluate((el) => (el as unknown as { h: number }).h)).toBe(0.25);
  expect(await page.locator('#b').evaluate((el) => (el as unknown as { scheme: string }).scheme)).toBe('bspline');
  await page.locator('#b').evaluate((el) => { (el as unknown as { n: number }).n = 2; });
  await expect.poll(async () => (await changes(page)).map((c) => [c.id, c.detail.design.N])).toEqual([['a', 2], ['b', 2]]);
  await expect(editorOf(page, 'b').locator('path.curve')).not.toHaveAttribute('d', before!);
  expect(await page.locator('#a').evaluate((el) => (el as unknown as { scheme: string }).scheme)).toBe('pitolli');
  // A value a link refuses is refused here, with the link's reason, and changes nothing.
  const reason = await page.locator('#a').evaluate((el) => (el as unknown as { set(d: object): string | null }).set({ h: 9 }));
  expect(reason).toContain('h must be');
  expect(await page.locator('#a').evaluate((el) => (el as unknown as { h: number }).h)).toBe(0.25);
  // readonly: no controls, and a drag moves nothing.
  await page.locator('#b').evaluate((el) => el.setAttribute('readonly', ''));
  await expect(page.locator('#b').getByRole('slider', { name: 'N', exact: true })).toBeHidden();
  const corner = (await editorOf(page, 'b').locator('.handle').nth(1).boundingBox())!;
  await page.mouse.move(corner.x + corner.width / 2, corner.y + corner.height / 2);
  await page.mouse.down();
  await page.mouse.move(corner.x + 60, corner.y + 40, { steps: 5 });
  await page.mouse.up();
  expect(await page.locator('#b').evaluate((el) => (el as unknown as { points: number[][] }).points[1])).toEqual([2, 0]);
  expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
});

test.describe('on a phone', () => {
  test.use(TOUCH_DEVICES[0]);

  test('a finger drags a point of an element: one change event when it is lifted, none during the drag', async ({ page, baseURL }) => {
    await openHost(page, baseURL!);
    const handle = editorOf(page, 'a').locator('.handle').first();
    await handle.scrollIntoViewIfNeeded();
    await expect(editorOf(page, 'a').locator('.handle')).toHaveCount(5);
    const box = (await handle.boundingBox())!;
    const from = [box.x + box.width / 2, box.y + box.height / 2] as const;
    const start = await page.locator('#a').evaluate((el) => (el as unknown as { points: number[][] }).points[0]);
    await touchGesture(page, [from], [[40, 30]], 12);
    await expect.poll(async () => (await changes(page)).length).toBe(1);
    const [change] = await changes(page);
    expect(change!.id).toBe('a');
    const moved = (change!.detail.design.points as number[][])[0]!;
    expect(moved[0]).toBeGreaterThan(start![0]!);
    expect(moved[1]).not.toBe(start![1]);
    expect(await page.locator('#a').evaluate((el) => (el as unknown as { points: number[][] }).points[0])).toEqual(moved);
    // The other element did not move.
    expect(await page.locator('#b').evaluate((el) => (el as unknown as { points: number[][] }).points[0])).toEqual([0, 0]);
  });
});

test('Element copies a <script> and a <ripplet-editor> of the current design, which a foreign page shows as it is', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, '#family=bspline&N=2&M=2&closed=0&pts=0,0;1,1;2,0;3,1;4,0');
  await page.getByRole('button', { name: 'Element', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Element code copied' })).toBeVisible();
  const snippet = await page.evaluate(() => navigator.clipboard.readText());
  expect(snippet).toContain(`<script type="module" src="${baseURL}element.js"></script>`);
  expect(snippet).toContain('scheme="bspline" n="2" m="2" points="0,0;1,1;2,0;3,1;4,0" closed="false"');
  const appCurve = await page.locator('svg[aria-label="Curve editor"] path.curve').getAttribute('d');

  await host.open(page, `${snippet}<script src="/host.js"></script>`, { head: head(new URL(baseURL!).origin) });
  const editor = page.locator('ripplet-editor svg[aria-label="Curve editor"]');
  await expect(editor.locator('.handle')).toHaveCount(5);
  await expect(editor.locator('path.curve')).toHaveAttribute('d', /^M/);
  const state = await page.locator('ripplet-editor').evaluate((el) => (el as unknown as { state: { design: Record<string, unknown> } }).state.design);
  expect(state).toMatchObject({ scheme: 'bspline', N: 2, M: 2, closed: false, points: [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]] });
  // Level auto: as fine as the element's own size asks, which need not be the app's.
  expect(appCurve).toMatch(/^M/);
  expect((await editor.locator('path.curve').getAttribute('d'))!.match(/-?\d+(?:\.\d+)?(?:e-?\d+)?/g)!.length / 2).toBeGreaterThan(100);
});

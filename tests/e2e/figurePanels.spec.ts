import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { hashParams, openApp } from './app';

/*
 * A side-by-side figure is two complete figures: each panel draws what the same panel draws when it is opened
 * alone (fig=…/left, fig=…/right), and what its caption names.
 */

type Side = 'left' | 'right';
const editorOf = (page: Page, side: Side): Locator => page.locator(`svg[aria-label="${side === 'left' ? 'Curve editor' : 'Curve editor (right)'}"]`);
const sfOf = (page: Page, side: Side): Locator => page.locator(`.panel-sf[data-panel="${side}"]`);

/** What one panel draws: its reference curves, its iteration polygons (level paths) and its S f lines. */
async function drawn(page: Page, side: Side, alone = false): Promise<{ overlays: string[]; polygons: number; sf: string[] }> {
  const editor = editorOf(page, alone ? 'left' : side);
  const sf = sfOf(page, alone ? 'left' : side);
  const overlays = await editor.locator('g[data-layer="compare"] path').evaluateAll((paths) => paths.map((p) => `${p.getAttribute('class')}`));
  const polygons = await editor.locator('g[data-layer="iterations"] path.iteration-line').evaluateAll((paths) =>
    paths.reduce((count, p) => count + ((p.getAttribute('d') ?? '').match(/M/g)?.length ?? 0), 0));
  const lines = (await sf.isVisible()) ? await sf.locator('path.sf-operator').evaluateAll((paths) => paths.map((p) => `${p.getAttribute('data-scheme')}|${p.getAttribute('class')}`)) : [];
  return { overlays, polygons, sf: lines };
}

/** Waits until a panel has drawn `ready` and what it draws has stopped changing between two reads. */
async function settled(page: Page, side: Side, ready: (d: Awaited<ReturnType<typeof drawn>>) => boolean, alone = false) {
  let last = '';
  await expect.poll(async () => {
    const now = await drawn(page, side, alone);
    const key = JSON.stringify(now);
    const same = key === last && ready(now);
    last = key;
    return same;
  }, { intervals: [200, 300, 500], timeout: 25_000 }).toBe(true);
  return JSON.parse(last) as Awaited<ReturnType<typeof drawn>>;
}

type Drawn = Awaited<ReturnType<typeof drawn>>;
const cases: readonly { figure: number; ready: Record<Side, (d: Drawn) => boolean>; expected: Record<Side, (d: Awaited<ReturnType<typeof drawn>>) => void> }[] = [
  {
    // The first two iterations of each scheme: levels 0, 1 and 2, the control polygon first.
    figure: 3,
    ready: { left: (d) => d.polygons >= 3, right: (d) => d.polygons >= 3 },
    expected: { left: (d) => expect(d.polygons).toBe(3), right: (d) => expect(d.polygons).toBe(3) },
  },
  {
    // h = 0.5, 0.25 and the B-spline beside the live h = 0.75 (the caption's solid line), on each side.
    figure: 6,
    ready: { left: (d) => d.overlays.length >= 3, right: (d) => d.overlays.length >= 3 },
    expected: {
      left: (d) => expect(d.overlays).toHaveLength(3),
      right: (d) => {
        expect(d.overlays).toHaveLength(3);
        expect(d.overlays.filter((c) => c.includes('weight-thin'))).toHaveLength(1);
        expect(d.overlays.filter((c) => c.includes('line-dashed'))).toHaveLength(1);
        expect(d.overlays.filter((c) => c.includes('line-dotted'))).toHaveLength(1);
      },
    },
  },
  {
    // S_{h,2,2} f solid and the B-spline operator dashed on the left; S_{h,2,3} f solid on the right.
    figure: 7,
    ready: { left: (d) => d.sf.length >= 2 && d.overlays.length >= 1, right: (d) => d.sf.length >= 1 },
    expected: {
      left: (d) => {
        expect(d.sf).toEqual(['Pitolli h = 0.5, N = 2, M = 2|sf-operator line-solid', 'B-spline N = 2, M = 2|sf-operator line-dashed']);
        expect(d.overlays).toEqual(['overlay-line overlay-overlay line-dashed weight-normal']);
      },
      right: (d) => expect(d.sf).toEqual(['Pitolli h = 0.5, N = 2, M = 3|sf-operator line-solid']),
    },
  },
];

for (const { figure, ready, expected } of cases) {
  test(`Pitolli Fig. ${figure}: each panel side by side draws what it draws alone`, async ({ page }) => {
    await openApp(page, `#fig=pitolli-${figure}`);
    await expect(editorOf(page, 'right')).toBeVisible();
    const side = { left: await settled(page, 'left', ready.left), right: await settled(page, 'right', ready.right) };
    for (const panel of ['left', 'right'] as const) {
      expected[panel](side[panel]);
      await openApp(page, `#fig=pitolli-${figure}/${panel}`);
      await expect(editorOf(page, 'right')).toHaveCount(0);
      const alone = await settled(page, panel, ready[panel], true);
      expect(alone, `the ${panel} panel opened alone`).toEqual(side[panel]);
    }
  });
}

test('Fig. 7 draws S_{h,2,3} f as the right panel’s main view, above its editor, on screen', async ({ page }) => {
  await openApp(page, '#fig=pitolli-7');
  const chart = sfOf(page, 'right').getByRole('img', { name: 'Operator S f (right)', exact: true });
  await expect(chart.locator('path.sf-operator[data-scheme="Pitolli h = 0.5, N = 2, M = 3"]')).toHaveAttribute('d', /^M/);
  const box = (await chart.boundingBox())!;
  expect(box.y + box.height).toBeLessThan(800);
  expect(box.y + box.height).toBeLessThanOrEqual((await editorOf(page, 'right').boundingBox())!.y);
  await expect(sfOf(page, 'left').locator('path.sf-operator')).toHaveCount(2);
});

test('Figs. 2 and 3 open on the captioned number of iterations, 3 and 2', async ({ page }) => {
  await openApp(page, '#fig=pitolli-2');
  await expect(page.locator('.iteration-readout')).toContainText('Level 3 of 3: 40 points');
  // Levels 0, 1 and 2 fainter, level 3 with its points.
  await expect.poll(async () => (await drawn(page, 'left')).polygons).toBe(4);
  await openApp(page, '#fig=pitolli-3');
  await expect(page.locator('.iteration-readout')).toContainText('Level 2 of 2: 20 points');
  const current = (side: Side) => editorOf(page, side).locator('g[data-layer="iterations"] path.iteration-line:not(.iteration-earlier)');
  // Chaikin doubles the 5 points twice; the ternary scheme (17) triples them twice.
  await expect.poll(async () => ((await current('left').getAttribute('d')) ?? '').split('L').length).toBe(20);
  await expect.poll(async () => ((await current('right').getAttribute('d')) ?? '').split('L').length).toBe(45);
});

test('Undo and Redo step through a figure’s parts as one history', async ({ page }) => {
  await openApp(page);
  await page.getByRole('region', { name: 'Teaching', exact: true }).getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).click();
  await expect(editorOf(page, 'right')).toBeVisible();
  await page.getByRole('button', { name: 'Right', exact: true }).click();
  await expect(editorOf(page, 'right')).toHaveCount(0);
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-6/right');
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect(editorOf(page, 'right')).toBeVisible();
  await expect(page.locator('.figure-caption')).toBeVisible();
  await expect(page.getByRole('button', { name: 'Left', exact: true })).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-6');
  await expect(editorOf(page, 'right').locator('g[data-layer="compare"] path')).toHaveCount(3, { timeout: 25_000 });
  await page.getByRole('button', { name: 'Redo', exact: true }).click();
  await expect(editorOf(page, 'right')).toHaveCount(0);
  await expect(page.getByRole('button', { name: 'Right', exact: true })).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-6/right');
});

test('New design starts from Π_c with the default scheme in one undo step', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6');
  await expect(editorOf(page, 'right')).toBeVisible();
  await page.getByRole('button', { name: 'New design', exact: true }).click();
  await expect(editorOf(page, 'right')).toHaveCount(0);
  await expect(page.locator('.figure-caption')).toBeHidden();
  await expect.poll(async () => Object.fromEntries(await hashParams(page))).toMatchObject({ family: 'pitolli', h: '0.5', N: '2', M: '3', pts: '0,0;1,0;0.5,0.6666666666666666;1,1;0,1' });
  expect((await hashParams(page)).has('fig')).toBe(false);
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect(editorOf(page, 'right')).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).get('M')).toBe('2');
});

test('Function mode, the iterations, the cascade, the B-basis and the comb go into the link and come back', async ({ page }) => {
  const hash = '#family=pitolli&h=0.5&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1&fn=sin(x)%20*%20x&interval=-3,4&iter=1/4&cascade=1&bbasis=0,4&comb=1';
  await openApp(page, hash);
  await expect(page.getByRole('checkbox', { name: 'Function mode (S f)', exact: true })).toBeChecked();
  await expect(page.getByRole('textbox', { name: 'f(x)', exact: true })).toHaveValue('sin(x) * x');
  await expect(page.getByRole('spinbutton', { name: 'a', exact: true })).toHaveValue('-3');
  await expect(page.locator('.iteration-readout')).toContainText('Level 1 of 4');
  await expect(page.getByRole('checkbox', { name: 'Show cascade', exact: true })).toBeChecked();
  await expect.poll(async () => Object.fromEntries(await hashParams(page))).toMatchObject({ fn: 'sin(x) * x', interval: '-3,4', iter: '1/4', cascade: '1', bbasis: '0,4', comb: '1' });
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1&iter=5/4');
  await expect(page.locator('.notice-error')).toContainText('iter must be level/last with 0 ≤ level ≤ last');
});

import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp, setSlider } from './app';
import type { Design } from '../../src/state/types';

type XY = readonly [number, number];

const design = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: Design } } }).ripplet.state().design);

/**
 * A triangle, then a closed shape of a relative cubic (a dome from (0, 0) to (20, 0)) and a relative half
 * circle back (radius 10 about (10, 0), sweep 1: through (10, 10) in SVG's y-down coordinates).
 */
const D = 'M 40 0 l 5 0 l 0 5 z M 0 0 c 0 -10 20 -10 20 0 a 10 10 0 0 1 -20 0 z';
/** The nodes' y range is [0, 5]: y up is 5 − y. */
const up = ([x, y]: XY): XY => [x, 5 - y];

/** The second subpath, sampled here from the closed forms of its Bézier and its circle. */
function target(count: number): XY[] {
  const out: XY[] = [];
  for (let i = 0; i < count; i++) {
    const t = i / count;
    const s = 1 - t;
    out.push(up([3 * s * t * t * 20 + t * t * t * 20, 3 * s * s * t * -10 + 3 * s * t * t * -10]));
  }
  for (let i = 0; i < count; i++) {
    const a = (Math.PI * i) / count;
    out.push(up([10 + 10 * Math.cos(a), 10 * Math.sin(a)]));
  }
  return out;
}

/** The closed uniform cubic B-spline of the points (the limit of bsplineMask(3, 2)), from its span formula. */
function bspline(points: readonly XY[], perSpan: number): XY[] {
  const n = points.length;
  const out: XY[] = [];
  for (let i = 0; i < n; i++) {
    const [p0, p1, p2, p3] = [0, 1, 2, 3].map((k) => points[(i + k) % n]!) as [XY, XY, XY, XY];
    for (let j = 0; j < perSpan; j++) {
      const u = j / perSpan;
      const b = [(1 - u) ** 3, 3 * u ** 3 - 6 * u ** 2 + 4, -3 * u ** 3 + 3 * u ** 2 + 3 * u + 1, u ** 3].map((v) => v / 6);
      out.push([b[0]! * p0[0] + b[1]! * p1[0] + b[2]! * p2[0] + b[3]! * p3[0], b[0]! * p0[1] + b[1]! * p1[1] + b[2]! * p2[1] + b[3]! * p3[1]]);
    }
  }
  return out;
}

/** The largest distance from a point of `from` to the closed polyline `to`. */
function oneWay(from: readonly XY[], to: readonly XY[]): number {
  let worst = 0;
  for (const [px, py] of from) {
    let best = Infinity;
    for (let i = 0; i < to.length; i++) {
      const [ax, ay] = to[i]!;
      const [bx, by] = to[(i + 1) % to.length]!;
      const [dx, dy] = [bx - ax, by - ay];
      const t = Math.min(1, Math.max(0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy || 1)));
      best = Math.min(best, Math.hypot(ax + t * dx - px, ay + t * dy - py));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

test('an SVG path with a relative cubic and arc comes in; a polygon fitted to a chosen subpath reports its true error; one Undo goes back', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page, '#family=bspline&N=3&M=2&closed=1&pts=0,0;1,0;1,1;0,1');
  const before = await design(page);
  await page.getByLabel('Points as text', { exact: false }).fill(D);
  await page.getByRole('button', { name: 'Set points', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: '2 subpaths' })).toContainText('y points up');
  expect(await design(page)).toEqual(before);
  // The drawing's legend names the dashed path drawn under it.
  const legend = page.locator('.editor-legend-list li[data-entry="imported"]');
  await expect(legend).toHaveText('imported path (dashed)');

  const subpath = page.getByLabel('Subpath', { exact: true });
  await expect(subpath.locator('option')).toHaveText(['1: closed, 3 segments (M L Z)', '2: closed, 2 segments (M C A Z)']);
  await subpath.selectOption({ label: '2: closed, 2 segments (M C A Z)' });
  await page.getByLabel('Control points', { exact: true }).fill('10');
  await page.getByRole('button', { name: 'Fit control polygon', exact: true }).click();
  const report = page.locator('.imported-report');
  // The fit runs in its worker, off the page: a loaded test machine makes it take seconds.
  await expect(report).toContainText('Fitted 10 control points to subpath 2: max error ', { timeout: 30_000 });
  await expect(page.getByRole('button', { name: 'Fit control polygon', exact: true })).toBeEnabled();

  const fitted = await design(page);
  expect(fitted.points).toHaveLength(10);
  expect(fitted.closed).toBe(true);
  const reported = Number((await report.textContent())!.match(/max error ([\d.e-]+)/)![1]);
  const curve = bspline(fitted.points, 60);
  const shape = target(600);
  const independent = Math.max(oneWay(shape, curve), oneWay(curve, shape));
  expect(independent).toBeGreaterThan(0);
  expect(Math.abs(reported - independent)).toBeLessThan(0.01 * independent + 1e-3);
  // The fit is close: a tenth of a unit on a shape 20 wide.
  expect(reported).toBeLessThan(0.1);

  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(before);
  await page.getByRole('button', { name: 'Forget the path', exact: true }).click();
  await expect(legend).toHaveCount(0);
});

/** A file with a quadratic and its smooth continuation (Q, T) and a polygon, in a 100 × 50 viewBox (y down). */
const FILE = `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 50"><path d="M 10 40 Q 30 0 50 40 T 90 40"/><polygon points="10,45 90,45 50,49"/></svg>`;

test('Open SVG file… lists each shape’s subpaths, mirrors y within the viewBox, fits one; h swept on the fit is measured again', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page);
  await page.getByRole('button', { name: 'Set points', exact: true }).waitFor();
  await page.locator('.points-card input[type=file]').setInputFiles({ name: 'logo.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(FILE) });
  await expect(page.getByRole('status').filter({ hasText: '2 subpaths' })).toContainText('each y is mirrored within 0 to 50');
  const subpath = page.getByLabel('Subpath', { exact: true });
  await expect(subpath.locator('option')).toHaveText(['1: open, 2 segments (M Q T), path 1 of 2', '2: closed, 3 segments (M L Z), polygon 2 of 2']);

  // The polygon's nodes, y up within the viewBox: 50 − y.
  await subpath.selectOption({ index: 1 });
  await page.getByRole('button', { name: 'Use its nodes', exact: true }).click();
  await expect.poll(async () => (await design(page)).points).toEqual([[10, 5], [90, 5], [50, 1]]);
  expect((await design(page)).closed).toBe(true);

  await subpath.selectOption({ index: 0 });
  await page.getByLabel('Control points', { exact: true }).fill('8');
  await page.getByRole('button', { name: 'Fit control polygon', exact: true }).click();
  const report = page.locator('.imported-report');
  await expect(report).toContainText('Fitted 8 control points to subpath 1: max error ', { timeout: 30_000 });
  const fitted = await design(page);
  expect(fitted.points).toHaveLength(8);
  expect(fitted.closed).toBe(false);
  // The arch runs from (10, 10) up to (50, 10) and down to (90, 10), y up; the fit's ends are near them.
  const xs = fitted.points.map(([x]) => x);
  expect(Math.min(...xs)).toBeLessThan(20);
  expect(Math.max(...xs)).toBeGreaterThan(80);
  const fitError = Number((await report.textContent())!.match(/max error ([\d.e-]+)/)![1]);
  expect(fitError).toBeLessThan(1);

  // Sweeping h on the result: the curve moves, the points stay, and its distance is measured again.
  await setSlider(page, 'h', 0.25);
  const now = page.locator('.imported-now');
  await expect(now).toContainText('With the design as it is now, the curve is at most ', { timeout: 30_000 });
  // The line can show before the measurement of the new h is in: wait for that one.
  const nowError = async () => Number(((await now.textContent()) ?? '').match(/at most ([\d.e-]+)/)?.[1]);
  await expect.poll(nowError, { timeout: 30_000 }).not.toBe(fitError);
  expect(await nowError()).not.toBeNaN();
  expect((await design(page)).points).toEqual(fitted.points);
});

test('a bad or huge pasted path gets a specific message and changes nothing', async ({ page }) => {
  await openApp(page);
  const before = await design(page);
  const text = page.getByLabel('Points as text', { exact: false });
  const set = page.getByRole('button', { name: 'Set points', exact: true });
  const alert = page.getByRole('alert').filter({ hasText: 'The SVG path was not used' });
  await text.fill('M 0 0 C 1 1 2');
  await set.click();
  await expect(alert).toContainText('The SVG path was not used: the path cannot be read');
  await expect(alert).toContainText('Nothing was changed.');
  await text.fill(`M 0 0${' l 1 1'.repeat(20_001)}`);
  await set.click();
  await expect(alert).toContainText('the path has 20002 segments; Ripplet reads paths of at most 20000');
  await text.fill('M 0 0 L 1e300 0 L 1 1 Z');
  await set.click();
  await expect(alert).toContainText('coordinates must be at most');
  expect(await design(page)).toEqual(before);
});

import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { centreOf, controlPoint, curveData, DEFAULT_HASH, openApp, pathPoints, settled } from './app';
import { limitPoints } from '../../src/core/index';
import { makeMask } from '../../src/schemes/index';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design }; frame(): { level: number } | null; crashWorker(): void };

const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);
const alerts = (page: Page) => page.getByRole('alert');

/** Whether the drawn closed curve is the core's limit curve of the current design at the frame's level, to 1e-5. */
async function drawsCurrentDesign(page: Page): Promise<boolean> {
  const d = await design(page);
  const level = await page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.frame()?.level ?? null);
  if (level === null) return false;
  const expected = limitPoints(Float64Array.from(d.points.flat()), makeMask(d.scheme), level, { closed: d.closed });
  const drawn = pathPoints(await curveData(page));
  return drawn.length * 2 === expected.length && drawn.every(([x, y], i) => Math.abs(x - expected[2 * i]!) <= 1e-5 && Math.abs(y - expected[2 * i + 1]!) <= 1e-5);
}

test('a worker crash in the middle of a drag is reported, keeps the dragged design, and the next edit draws again', async ({ page }) => {
  await openApp(page, DEFAULT_HASH);
  // The editor's legend and strip arrive late and move the drawing: aim once the page is whole.
  await settled(page);
  const start = await design(page);
  const [sx, sy] = await centreOf(controlPoint(page, 3));
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  await page.mouse.move(sx + 30, sy + 20, { steps: 4 });
  await page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.crashWorker());
  await page.mouse.move(sx + 60, sy + 40, { steps: 4 });
  await page.mouse.up();

  await expect(alerts(page).filter({ hasText: 'The computation stopped unexpectedly and was restarted.' })).toBeVisible();
  const dragged = await design(page);
  expect(dragged.points[2]).not.toEqual(start.points[2]);
  // Only the dragged point moved.
  expect(dragged.points.filter((_, i) => i !== 2)).toEqual(start.points.filter((_, i) => i !== 2));
  expect({ ...dragged, points: [] }).toEqual({ ...start, points: [] });
  await expect.poll(() => drawsCurrentDesign(page)).toBe(true);

  // The restarted worker answers the next edit.
  await controlPoint(page, 1).focus();
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => (await design(page)).points[0]).toEqual([0, 0.1]);
  await expect.poll(() => drawsCurrentDesign(page)).toBe(true);

  // The drag is one undo step, crash or not.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(start);
});

/** 400 points on a wobbly circle, Pitolli N = 6, M = 3: a scene over the main thread's budget, so its frames go to the worker. */
function workerScene(count = 400): string {
  const points = Array.from({ length: count }, (_, i) => {
    const t = (2 * Math.PI * i) / count;
    const r = 1 + 0.15 * Math.sin(9 * t);
    return `${(r * Math.cos(t)).toFixed(4)},${(r * Math.sin(t)).toFixed(4)}`;
  });
  return `#family=pitolli&h=0.5&N=6&M=3&closed=1&level=8&pts=${points.join(';')}`;
}

test('a worker that does not answer is restarted after its time-out, and the edit is drawn after all', async ({ page }) => {
  // No valid request runs long (every level is capped), so the hang is simulated: the next frame request
  // after the flag is set is swallowed on its way to the worker, once.
  await page.addInitScript(() => {
    const Real = window.Worker;
    const flags = window as unknown as { swallowNextFrame: boolean };
    flags.swallowNextFrame = false;
    window.Worker = class extends Real {
      override postMessage(message: unknown, transfer?: Transferable[] | StructuredSerializeOptions): void {
        if (flags.swallowNextFrame && (message as { type?: string } | null)?.type === 'frame') {
          flags.swallowNextFrame = false;
          return;
        }
        super.postMessage(message, transfer as Transferable[]);
      }
    };
  });
  await openApp(page, workerScene());
  const before = await curveData(page);
  const [x, y] = (await design(page)).points[2]!;
  await page.evaluate(() => {
    (window as unknown as { swallowNextFrame: boolean }).swallowNextFrame = true;
  });
  const started = Date.now();
  await controlPoint(page, 3).focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect(alerts(page).filter({ hasText: 'The computation did not answer within 4 s and was restarted.' })).toBeVisible();
  expect(Date.now() - started).toBeGreaterThanOrEqual(3500);
  await expect.poll(() => curveData(page)).not.toBe(before);
  await expect.poll(() => drawsCurrentDesign(page)).toBe(true);
  const [nx, ny] = (await design(page)).points[2]!;
  expect([nx - x, ny - y].map((v) => Number(v.toFixed(9)))).toEqual([0.1, 0]);
});

test('where no Worker can be constructed (a host page\'s worker-src), the app computes on the page and says so', async ({ page }) => {
  await page.addInitScript(() => {
    window.Worker = function Worker(): never {
      throw new DOMException("Refused to create a worker: it violates the policy 'worker-src'.", 'SecurityError');
    } as unknown as typeof Worker;
  });
  // 400 points at N = 6 is larger than the frame's own budget: it would go to the worker.
  const points = Array.from({ length: 400 }, (_, i) => {
    const t = (2 * Math.PI * i) / 400;
    return `${(Math.cos(t) * (1 + 0.2 * Math.sin(5 * t))).toFixed(4)},${Math.sin(t).toFixed(4)}`;
  }).join(';');
  await openApp(page, `#family=pitolli&h=0.5&N=6&M=3&closed=1&pts=${points}`);
  await expect(page.getByRole('status').filter({ hasText: 'Web workers could not be started here (SecurityError' })).toHaveCount(1);
  await expect.poll(() => drawsCurrentDesign(page)).toBe(true);
  await controlPoint(page, 2).focus();
  const before = await curveData(page);
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(() => curveData(page)).not.toBe(before);
  await expect.poll(() => drawsCurrentDesign(page)).toBe(true);
});

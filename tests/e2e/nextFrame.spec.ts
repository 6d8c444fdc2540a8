import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { curve, settled, slider } from './app';

/**
 * The app's own probe (src/ui/latency.ts) says, in each ripplet:input-to-paint measure, how many animation
 * frames an input waited for its result; 0 is drawn in the first frame after it. A worker's reply to a key
 * press is held by Chromium until the next frame is out, so only a frame computed in the animation frame
 * itself waits none.
 */
async function framesWaited(page: Page, input: () => Promise<void>): Promise<number[]> {
  await page.evaluate(() => performance.clearMeasures('ripplet:input-to-paint'));
  await input();
  await expect.poll(() => page.evaluate(() => performance.getEntriesByName('ripplet:input-to-paint').length)).toBeGreaterThan(0);
  return page.evaluate(() =>
    (performance.getEntriesByName('ripplet:input-to-paint') as PerformanceMeasure[]).map((e) => (e.detail as { framesWaited: number }).framesWaited),
  );
}

/** Opens the default scene on a CPU slowed twentyfold, so that its first frames are slow, then at full speed. */
async function openAfterSlowStart(page: Page): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 20 });
  // Twenty times slower, the first curve takes longer than a check's usual ten seconds.
  await page.goto('./');
  await expect(curve(page)).toHaveAttribute('d', /^M/, { timeout: 40_000 });
  await settled(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
  await settled(page);
}

// A page loaded on a CPU slowed twentyfold takes seconds; a busy machine doubles that.
test.describe.configure({ timeout: 60_000 });

// One slow start for both inputs: it costs most of the test, and the second input proves as much after the first.
test('every change of N by an arrow key and every scheme switch is drawn in the first frame after it, even after a slow start', async ({ page }) => {
  await openAfterSlowStart(page);
  await slider(page, 'N').focus();
  for (let press = 0; press < 6; press++) {
    const waited = await framesWaited(page, () => page.keyboard.press('ArrowRight'));
    expect(waited, `press ${press + 1}`).toEqual(waited.map(() => 0));
  }
  expect(await page.evaluate(() => (window as unknown as { ripplet: { frame(): { scheme: { N: number } } } }).ripplet.frame().scheme.N)).toBe(8);
  const scheme = page.getByRole('combobox', { name: 'Scheme', exact: true });
  for (const choice of ['bspline', 'pitolli', 'bspline', 'pitolli']) {
    const waited = await framesWaited(page, () => scheme.selectOption(choice).then(() => undefined));
    expect(waited, `switch to ${choice}`).toEqual(waited.map(() => 0));
  }
});

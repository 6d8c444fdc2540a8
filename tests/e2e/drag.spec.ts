import { test, expect } from './fixtures';
import { centreOf, closedCurveMean, controlPoint, curveData, hashParams, linkPoints, openApp, pageToData, settled } from './app';

test('dragging a control point moves it with the pointer and redraws the curve', async ({ page }) => {
  await openApp(page);
  // The panels after the first frame arrive in chunks of their own and can move the drawing: aim once it is still.
  await settled(page);
  const before = await curveData(page);
  const meanBefore = await closedCurveMean(page);

  const handle = controlPoint(page, 2);
  const [sx, sy] = await centreOf(handle);
  const target = [sx + 90, sy - 60] as const;
  await page.mouse.move(sx, sy);
  await page.mouse.down();
  await page.mouse.move(sx + 45, sy - 30, { steps: 5 });
  await page.mouse.move(target[0], target[1], { steps: 5 });

  // Mid-gesture, before the button is released, the handle is already under the pointer.
  await expect.poll(async () => {
    const [x, y] = await centreOf(handle);
    return Math.hypot(x - target[0], y - target[1]);
  }).toBeLessThan(1.5);
  await page.mouse.up();

  await expect.poll(() => curveData(page)).not.toBe(before);

  // The point in data coordinates is where the pointer was, through the curve's own screen matrix.
  const dropped = await pageToData(page, target);
  const pixel = Math.abs((await pageToData(page, [target[0] + 1, target[1]]))[0] - dropped[0]);
  // The link is written throttled, so it may first hold a point from the middle of the drag: wait for the drop.
  await expect.poll(async () => {
    const point = linkPoints(await hashParams(page))[1];
    return point === undefined ? Infinity : Math.hypot(point[0] - dropped[0], point[1] - dropped[1]) / pixel;
  }).toBeLessThan(2);
  const moved = linkPoints(await hashParams(page))[1]!;
  expect(Math.abs(moved[0] - dropped[0])).toBeLessThan(2 * pixel);
  expect(Math.abs(moved[1] - dropped[1])).toBeLessThan(2 * pixel);

  // The closed curve's vertex mean is the control points' mean, so it moves by (P2' − P2) / 5.
  const meanAfter = await closedCurveMean(page);
  expect(meanAfter[0] - meanBefore[0]).toBeCloseTo((moved[0] - 1) / 5, 4);
  expect(meanAfter[1] - meanBefore[1]).toBeCloseTo((moved[1] - 0) / 5, 4);
});

import type { Frame, Locator, Page } from '@playwright/test';
import { expect } from './fixtures';
import type { Mask } from '../../src/core/index';

/** The share link of the default scene: Pitolli h = 0.5, N = 2, M = 3 on the closed polygon Π_c. */
export const DEFAULT_HASH = '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

export type XY = readonly [number, number];

/** Opens the app (optionally at a share link) and waits until the limit curve is drawn. */
export async function openApp(page: Page, hash = ''): Promise<void> {
  await page.goto(`./${hash}`);
  await expect(curve(page)).toHaveAttribute('d', /^M/);
  // The page is hidden until every view has been drawn once, over a few frames after the curve's (src/main.ts).
  await expect(page.locator('#app')).toBeVisible();
}

export function curve(page: Page): Locator {
  return page.locator('svg[aria-label="Curve editor"] path.curve');
}

/** The handle of control point k (counting from 1); its accessible name also holds its coordinates. */
export function controlPoint(page: Page, k: number): Locator {
  return page.locator(`svg[aria-label="Curve editor"] .handle[data-index="${k - 1}"]`);
}

export function slider(page: Page, name: string): Locator {
  return page.getByRole('slider', { name, exact: true });
}

/** The limit curve's path data. */
export async function curveData(page: Page): Promise<string> {
  return (await curve(page).getAttribute('d')) ?? '';
}

/** The vertices of an M/L/Z path, in order (the closing Z adds none). */
export function pathPoints(d: string): XY[] {
  const numbers = d.match(/-?\d+(?:\.\d+)?(?:e[-+]?\d+)?/gi)?.map(Number) ?? [];
  const points: XY[] = [];
  for (let i = 0; i + 1 < numbers.length; i += 2) points.push([numbers[i]!, numbers[i + 1]!]);
  return points;
}

/** The titles of the mask chart's bars, in index order. */
export async function maskTitles(page: Page): Promise<string[]> {
  return page.locator('svg[aria-label="Mask coefficients"] rect > title').allTextContents();
}

/** The titles the mask chart must show for `mask`: "a3 = 0.75", String(value) of each a_k. */
export function titlesOf(mask: Mask): string[] {
  return Array.from(mask.coefficients, (value, k) => `a${k} = ${String(value)}`);
}

/** Waits until the mask chart shows exactly `mask`'s coefficients. */
export async function expectMask(page: Page, mask: Mask): Promise<void> {
  await expect.poll(() => maskTitles(page)).toEqual(titlesOf(mask));
}

/** Sets a range slider to `value` and returns the value it actually took (after step snapping). */
export async function setSlider(page: Page, name: string, value: number): Promise<number> {
  const input = slider(page, name);
  await input.fill(String(value));
  return Number(await input.inputValue());
}

/** The current share-link parameters. */
export async function hashParams(page: Page): Promise<URLSearchParams> {
  return new URLSearchParams((await page.evaluate(() => location.hash)).replace(/^#/, ''));
}

/** The control points written in the share link. */
export function linkPoints(params: URLSearchParams): XY[] {
  return (params.get('pts') ?? '').split(';').filter(Boolean).map((pair) => {
    const [x, y] = pair.split(',').map(Number);
    return [x!, y!] as const;
  });
}

/** The mean of a list of points. */
export function mean(points: readonly XY[]): XY {
  let x = 0, y = 0;
  for (const p of points) {
    x += p[0];
    y += p[1];
  }
  return [x / points.length, y / points.length];
}

/**
 * The mean of a closed limit curve's vertices. The vertices are γ(i / M^J) over whole periods, and
 * the shifts of φ sum to 1, so this mean equals the control points' mean at every level J.
 */
export async function closedCurveMean(page: Page): Promise<XY> {
  const d = await curveData(page);
  expect(d.endsWith('Z'), 'the limit curve is closed').toBe(true);
  return mean(pathPoints(d));
}

/** Maps a point in the curve's data coordinates to page pixels, through the path's own screen matrix. */
export async function dataToPage(page: Page, p: XY): Promise<XY> {
  return curve(page).evaluate((path, [x, y]) => {
    const m = (path as SVGGraphicsElement).getScreenCTM()!;
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f] as const;
  }, p);
}

/** Maps page pixels back to the curve's data coordinates. */
export async function pageToData(page: Page, s: XY): Promise<XY> {
  return curve(page).evaluate((path, [x, y]) => {
    const m = (path as SVGGraphicsElement).getScreenCTM()!.inverse();
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f] as const;
  }, s);
}

/** The centre of an element's bounding box, in page pixels. */
export async function centreOf(locator: Locator): Promise<XY> {
  const box = await locator.boundingBox();
  if (!box) throw new Error('the element has no bounding box');
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/**
 * Waits until the page (or a frame) has drawn all it will: no change to its DOM for `frames` animation frames in a row.
 * For pictures and audits of a whole view, where no single element says that the last panel is in.
 */
export async function settled(target: Page | Frame, frames = 5): Promise<void> {
  await target.evaluate(
    (quiet) =>
      new Promise<void>((resolve) => {
        let still = 0;
        const observer = new MutationObserver(() => (still = 0));
        observer.observe(document.documentElement, { subtree: true, childList: true, attributes: true, characterData: true });
        const tick = (): void => {
          if (++still >= quiet) {
            observer.disconnect();
            resolve();
          } else requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
      }),
    frames,
  );
}

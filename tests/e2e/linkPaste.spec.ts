import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { curve, hashParams, openApp } from './app';
import { figureById } from '../../src/state/figures';
import { formatLink } from '../../src/state/link/link';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design; teach: { lessons: { figure: string | null; sweep: readonly number[] | null } } } };
const state = (page: Page) => page.evaluate(() => {
  const { design, teach } = (window as unknown as { ripplet: Ripplet }).ripplet.state();
  return { design, figure: teach.lessons.figure, sweep: teach.lessons.sweep };
});

const BSPLINE = '#family=bspline&N=3&M=2&closed=1&pts=0,0;2,0;2,2;1,3;0,2';
const bspline: Design = { scheme: { family: 'bspline', N: 3, M: 2 }, points: [[0, 0], [2, 0], [2, 2], [1, 3], [0, 2]], closed: true, ends: 'free', level: 'auto' };
const fig4 = figureById('pitolli-4')!.parts[0]!.design;
const fig1 = figureById('pitolli-1')!.parts[0]!.design;

/** Sets the address bar's fragment in the open page, as a user pasting a link does. */
async function paste(page: Page, hash: string): Promise<void> {
  await page.evaluate((h) => {
    location.hash = h;
  }, hash);
}

test('a figure link pasted into an open tab opens its design and its figure, and the address bar keeps both', async ({ page }) => {
  await openApp(page, BSPLINE);
  expect((await state(page)).design).toEqual(bspline);
  const link = `${formatLink(fig4)}&fig=pitolli-4`;
  await paste(page, link);
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-4');
  expect((await state(page)).design).toEqual(fig4);
  await expect(page.locator('.figure-caption')).toBeVisible();
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(link);
  // Opening it was one step: Undo goes back to the B-spline design.
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(async () => (await state(page)).design).toEqual(bspline);
});

test('a pasted sweep link opens its design and its sweep together', async ({ page }) => {
  await openApp(page, BSPLINE);
  const link = `${formatLink(fig4)}&sweep=0.75,0.5`;
  await paste(page, link);
  await expect.poll(async () => (await state(page)).sweep).toEqual([0.75, 0.5]);
  expect((await state(page)).design).toEqual(fig4);
  await expect.poll(async () => (await hashParams(page)).get('sweep')).toBe('0.75,0.5');
  expect((await hashParams(page)).get('family')).toBe('pitolli');
});

test('fig=pitolli-1 alone opens the figure, cold or pasted, and the address bar then holds the whole design', async ({ page }) => {
  await openApp(page, '#fig=pitolli-1');
  expect((await state(page)).design).toEqual(fig1);
  expect((await state(page)).figure).toBe('pitolli-1');
  await expect(page.getByRole('alert')).toHaveText('');
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(`${formatLink(fig1)}&fig=pitolli-1`);

  await paste(page, BSPLINE);
  await expect.poll(async () => (await state(page)).design).toEqual(bspline);
  expect((await state(page)).figure).toBeNull();
  await paste(page, '#fig=pitolli-4');
  await expect.poll(async () => (await state(page)).design).toEqual(fig4);
  expect((await state(page)).figure).toBe('pitolli-4');
});

test('an unknown figure beside a design opens the design and says the figure was left out; alone it opens nothing', async ({ page }) => {
  await openApp(page, BSPLINE);
  await paste(page, `${formatLink(fig4)}&fig=pitolli-999`);
  await expect.poll(async () => (await state(page)).design).toEqual(fig4);
  await expect(page.getByRole('status').filter({ hasText: "The link names the figure 'pitolli-999', which does not exist" })).toContainText('its design was opened without it');
  expect((await state(page)).figure).toBeNull();

  await paste(page, '#fig=pitolli-999');
  await expect(page.getByRole('alert')).toContainText("The link was not opened: fig: there is no figure 'pitolli-999'");
  expect((await state(page)).design).toEqual(fig4);
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(formatLink(fig4));
});

test('Back and Forward follow the pasted links through the same path', async ({ page }) => {
  await openApp(page, BSPLINE);
  await paste(page, `${formatLink(fig4)}&fig=pitolli-4`);
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-4');
  await page.goBack();
  await expect.poll(async () => (await state(page)).design).toEqual(bspline);
  expect((await state(page)).figure).toBeNull();
  await page.goForward();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-4');
  expect((await state(page)).design).toEqual(fig4);
  await expect(curve(page)).toHaveAttribute('d', /^M/);
});

test('a link that cannot be read changes nothing, says why, and the address bar shows the design again', async ({ page }) => {
  await openApp(page, BSPLINE);
  await paste(page, '#family=bspline&N=3&M=2&pts=0,0');
  await expect(page.getByRole('alert')).toContainText('The link was not opened: pts: a closed curve needs at least 2 control points (at most 5000), got 1. The design stays as it was.');
  expect((await state(page)).design).toEqual(bspline);
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(formatLink(bspline));
});

test('Copy link holds every key of the address bar: the figure and the sweep too', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, `${formatLink(fig4)}&fig=pitolli-4`);
  await page.getByRole('button', { name: 'Copy link', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toBeVisible();
  const copied = new URL(await page.evaluate(() => navigator.clipboard.readText()));
  expect(copied.hash).toBe(await page.evaluate(() => location.hash));
  expect(copied.hash).toContain('&fig=pitolli-4');

  await paste(page, `${formatLink(fig4)}&sweep=0.25,0.75`);
  await expect.poll(async () => (await state(page)).sweep).toEqual([0.25, 0.75]);
  await page.getByRole('button', { name: 'Copy link', exact: true }).click();
  await expect.poll(async () => new URL(await page.evaluate(() => navigator.clipboard.readText())).hash).toBe(`${formatLink(fig4)}&sweep=0.25,0.75`);
});

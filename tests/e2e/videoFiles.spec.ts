import { readFile } from 'node:fs/promises';
import type { Download, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';
import { readGifHeader, readWebmHeader } from './mediaHeaders';

/** A recording of Sweep h holds the drawn sweep this long: the length the files must say. */
const SWEEP_SECONDS = 4;

/** Starts collecting downloads; `take(n)` waits until n have come. */
function downloads(page: Page): { take(count: number): Promise<Download[]> } {
  const seen: Download[] = [];
  page.on('download', (download) => void seen.push(download));
  return {
    async take(count) {
      await expect.poll(() => seen.length, { timeout: 60_000 }).toBeGreaterThanOrEqual(count);
      return seen.slice(0, count);
    },
  };
}

/** What Chromium's own demuxer says of a WebM: its duration (finite only when the file writes one) and frame size. */
async function playerView(page: Page, bytes: Buffer): Promise<{ duration: number; width: number; height: number }> {
  return page.evaluate(async (base64) => {
    const data = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const video = document.createElement('video');
    video.muted = true;
    video.preload = 'metadata';
    video.src = URL.createObjectURL(new Blob([data], { type: 'video/webm' }));
    await new Promise((resolve, reject) => {
      video.addEventListener('loadedmetadata', resolve, { once: true });
      video.addEventListener('error', () => reject(new Error('the video did not load')), { once: true });
    });
    return { duration: video.duration, width: video.videoWidth, height: video.videoHeight };
  }, bytes.toString('base64'));
}

/**
 * The GIF's first frame, decoded by the browser, as a grid of cells below the title line: for each, the share
 * of its pixels that differ from the frame's paper colour (its top-left pixel).
 */
async function gifInk(page: Page, bytes: Buffer, columns: number, rows: number, titleFraction: number): Promise<number[][]> {
  return page.evaluate(async ({ base64, columns, rows, titleFraction }) => {
    const data = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const image = new Image();
    image.src = URL.createObjectURL(new Blob([data], { type: 'image/gif' }));
    await image.decode();
    const canvas = document.createElement('canvas');
    [canvas.width, canvas.height] = [image.naturalWidth, image.naturalHeight];
    const context = canvas.getContext('2d', { willReadFrequently: true })!;
    context.drawImage(image, 0, 0);
    const { data: pixels, width, height } = context.getImageData(0, 0, canvas.width, canvas.height);
    const paper = [pixels[0]!, pixels[1]!, pixels[2]!];
    const top = Math.ceil(height * titleFraction);
    const grid: number[][] = [];
    for (let r = 0; r < rows; r++) {
      const line: number[] = [];
      for (let c = 0; c < columns; c++) {
        let inked = 0, all = 0;
        for (let y = top + Math.floor(((height - top) * r) / rows); y < top + Math.floor(((height - top) * (r + 1)) / rows); y++) {
          for (let x = Math.floor((width * c) / columns); x < Math.floor((width * (c + 1)) / columns); x++) {
            const i = 4 * (y * width + x);
            all++;
            if (Math.abs(pixels[i]! - paper[0]!) + Math.abs(pixels[i + 1]! - paper[1]!) + Math.abs(pixels[i + 2]! - paper[2]!) > 24) inked++;
          }
        }
        line.push(inked / all);
      }
      grid.push(line);
    }
    return grid;
  }, { base64: bytes.toString('base64'), columns, rows, titleFraction });
}

test('Record video of Sweep h saves a WebM whose header states its length and a looping GIF of that length, the same shape, filled', async ({ page }) => {
  // Four seconds of recording, then encoding: on a loaded machine the whole takes a while.
  test.setTimeout(120_000);
  await openApp(page);
  await page.getByRole('checkbox', { name: 'Include φ and mask charts', exact: true }).check();
  await page.getByLabel('Video format', { exact: true }).selectOption({ label: 'WebM and GIF' });
  await page.getByRole('button', { name: 'Sweep h', exact: true }).click();
  const files = downloads(page);
  const started = Date.now();
  await page.getByRole('button', { name: 'Record video', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Recording the sweep of h' })).toBeVisible();
  const saved = await files.take(2);
  const wall = (Date.now() - started) / 1000;
  const byName = new Map(saved.map((file) => [file.suggestedFilename(), file]));
  expect([...byName.keys()].sort()).toEqual(['ripplet-pitolli-h0.5-N2-M3.gif', 'ripplet-pitolli-h0.5-N2-M3.webm']);

  const webmBytes = await readFile((await byName.get('ripplet-pitolli-h0.5-N2-M3.webm')!.path())!);
  const webm = readWebmHeader(new Uint8Array(webmBytes));
  expect(webm.docType).toBe('webm');
  expect(webm.durationMs).not.toBeNull();
  const seconds = webm.durationMs! / 1000;
  expect(Number.isFinite(seconds)).toBe(true);
  // At least the sweep's length (a busy machine may add the last frame's time), never longer than the test waited.
  expect(seconds).toBeGreaterThan(SWEEP_SECONDS - 0.2);
  expect(seconds).toBeLessThanOrEqual(wall);
  // The media in the file runs as long as its header says, to within two frames (however slowly they came).
  expect(webm.blocks).toBeGreaterThan(2);
  const gap = webm.lastBlockMs / (webm.blocks - 1);
  expect(webm.lastBlockMs).toBeLessThanOrEqual(webm.durationMs!);
  expect(webm.durationMs! - webm.lastBlockMs).toBeLessThan(Math.max(400, 2 * gap));
  // The app's page lets no media load: the files are opened in a blank one, as a player would.
  const blank = await page.context().newPage();
  const player = await playerView(blank, webmBytes);
  expect(player.duration).toBeCloseTo(seconds, 1);
  await expect(page.getByRole('status').filter({ hasText: 'Saved ' })).toContainText(`${(Math.round(seconds * 10) / 10).toLocaleString('en')} s long`);

  const gifBytes = await readFile((await byName.get('ripplet-pitolli-h0.5-N2-M3.gif')!.path())!);
  const gif = readGifHeader(new Uint8Array(gifBytes));
  expect(gif.version).toBe('GIF89a');
  // The sweep is drawn at once: a frame like the last is not written again, but held.
  expect(gif.frames).toBeGreaterThanOrEqual(1);
  expect(gif.loops).toBe(0);
  // Its frames last the sweep, as the WebM's do (a busy encoder may drop the WebM's first few).
  expect(gif.totalDelayMs / 1000).toBeGreaterThan(SWEEP_SECONDS - 0.2);
  expect(gif.totalDelayMs / 1000).toBeLessThanOrEqual(wall);
  // The GIF is the video's frame, scaled down for slides.
  expect(gif.width).toBeGreaterThan(300);
  expect(gif.width).toBeLessThanOrEqual(640);
  expect(Math.abs(gif.width / gif.height - player.width / player.height)).toBeLessThan(0.02);
  expect(player.width).toBeGreaterThanOrEqual(1280);

  // Editor and charts cover the frame: in every column of a grid across it, some cell has ink.
  const grid = await gifInk(blank, gifBytes, 8, 4, 0.08);
  for (let c = 0; c < 8; c++) expect(Math.max(...grid.map((row) => row[c]!)), `column ${c + 1} of 8`).toBeGreaterThan(0.01);
});

test('a GIF of the iterations playing has a frame for each level and lasts no longer than it ran', async ({ page }) => {
  test.setTimeout(120_000);
  await openApp(page);
  await page.getByLabel('Video format', { exact: true }).selectOption({ label: 'GIF (for slides)' });
  const files = downloads(page);
  const started = Date.now();
  await page.getByRole('button', { name: 'Record video', exact: true }).click();
  const [file] = await files.take(1);
  const wall = (Date.now() - started) / 1000;
  expect(file!.suggestedFilename()).toBe('ripplet-pitolli-h0.5-N2-M3.gif');
  const gif = readGifHeader(new Uint8Array(await readFile((await file!.path())!)));
  const levels = 1 + (await page.evaluate(() => (window as unknown as { ripplet: { state(): { teach: { lessons: { iterations: { last: number } } } } } }).ripplet.state().teach.lessons.iterations.last));
  expect(levels).toBeGreaterThan(2);
  expect(gif.version).toBe('GIF89a');
  expect(gif.frames).toBeGreaterThanOrEqual(levels);
  expect(gif.totalDelayMs / 1000).toBeGreaterThan(0.5);
  expect(gif.totalDelayMs / 1000).toBeLessThanOrEqual(wall);
});

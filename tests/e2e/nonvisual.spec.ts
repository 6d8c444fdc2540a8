import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { centreOf, controlPoint, curve, curveData, dataToPage, DEFAULT_HASH, openApp, type XY } from './app';
import { seriousViolations } from './axe';

/** An open polygon whose points rise left to right: its limit curve (h = 0.5, a ripplet) rises too. */
const RISING = '#family=pitolli&h=0.5&N=2&M=3&closed=0&pts=0,0;0.25,0.3;0.5,0.45;0.75,0.8;1,1';

/** A recording stand-in for AudioContext, put in place before the page's scripts: it plays nothing. */
function installFakeAudio(): void {
  type Call = { param: string; method: string; value: number; time: number };
  const calls: Call[] = [];
  const sources: string[] = [];
  const param = (name: string) => ({
    value: 0,
    setValueAtTime: (value: number, time: number) => calls.push({ param: name, method: 'set', value, time }),
    linearRampToValueAtTime: (value: number, time: number) => calls.push({ param: name, method: 'ramp', value, time }),
  });
  const node = () => ({ connect: (target: unknown) => target, disconnect: () => {} });
  class FakeAudioContext {
    currentTime = 0;
    sampleRate = 8000;
    destination = node();
    createGain() { return { ...node(), gain: param('gain') }; }
    createStereoPanner() { return { ...node(), pan: param('pan') }; }
    createOscillator() {
      const index = sources.push('sine') - 1;
      return {
        ...node(),
        frequency: param(`frequency:${index}`),
        set type(type: string) { sources[index] = type; },
        start() {},
        stop() {},
      };
    }
    createBuffer(_channels: number, length: number) { const data = new Float32Array(length); return { getChannelData: () => data }; }
    createBufferSource() { sources.push('noise'); return { ...node(), buffer: null, loop: false, start() {}, stop() {} }; }
    resume() { return Promise.resolve(); }
  }
  Object.assign(window, { AudioContext: FakeAudioContext, __audio: { calls, sources } });
}

type AudioRecord = { calls: { param: string; method: string; value: number; time: number }[]; sources: string[] };
const audioRecord = (page: Page) => page.evaluate(() => (window as unknown as { __audio: AudioRecord }).__audio);

test('Listen plays a rising pitch along a rising arc, panned left to right; L on the focused curve plays it too', async ({ page }) => {
  await page.addInitScript(installFakeAudio);
  await openApp(page, RISING);
  // At half speed the trace lasts 8 s: long enough to be stopped before it ends, on a busy machine too.
  await page.getByRole('combobox', { name: 'Speed', exact: true }).selectOption('0.5');
  await page.getByRole('button', { name: 'Listen', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: /^Playing, 8 seconds/ })).toBeAttached();
  await page.keyboard.press('Escape');
  await expect(page.getByRole('status').filter({ hasText: 'Stopped.' })).toBeAttached();
  const record = await audioRecord(page);
  // The glide is the first oscillator: its frequencies in the order scheduled, one per time.
  const glide = record.calls.filter((c) => c.param === 'frequency:0');
  expect(glide.length).toBeGreaterThan(20);
  for (let i = 1; i < glide.length; i++) {
    expect(glide[i]!.time).toBeGreaterThan(glide[i - 1]!.time);
    expect(glide[i]!.value).toBeGreaterThanOrEqual(glide[i - 1]!.value);
  }
  expect(glide[0]!.value).toBeCloseTo(220, 6);
  expect(glide[glide.length - 1]!.value).toBeCloseTo(880, 6);
  expect(glide[glide.length - 1]!.time - glide[0]!.time).toBeCloseTo(8, 6);
  const pans = record.calls.filter((c) => c.param === 'pan').map((c) => c.value);
  expect(pans[0]).toBe(-1);
  expect(Math.max(...pans)).toBeCloseTo(1, 6);
  // A soft tick starts each span: an open curve of 5 points and support 4 (M = 3, N = 2) has 2 spans, so one tick inside.
  expect(record.sources.filter((type) => type === 'square').length).toBeGreaterThanOrEqual(1);

  const before = record.calls.length;
  await curve(page).focus();
  await page.keyboard.press('l');
  await expect.poll(async () => (await audioRecord(page)).calls.length).toBeGreaterThan(before);
});

test('φ at h < 0 plays noise where it is negative; the mask plays one tone per coefficient, pitch following its value', async ({ page }) => {
  await page.addInitScript(installFakeAudio);
  // h = −0.2, M = 3: the mask is [−1, 15, 30, 47, 30, 15, −1] / 45, and φ has negative lobes at its ends.
  await openApp(page, '#family=pitolli&h=-0.2&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await page.getByRole('button', { name: 'Listen to φ', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: /^Playing/ })).toBeAttached();
  expect((await audioRecord(page)).sources).toContain('noise');
  await page.keyboard.press('Escape');
  await expect(page.getByRole('status').filter({ hasText: 'Stopped.' })).toBeAttached();

  const before = (await audioRecord(page)).sources.length;
  await page.getByRole('button', { name: 'Listen to the mask', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: /^Playing, 2\.1 seconds/ })).toBeAttached();
  const record = await audioRecord(page);
  expect(record.sources.slice(before)).toEqual(Array(7).fill('sine'));
  const tones = record.sources.slice(before).map((_, k) => record.calls.find((c) => c.param === `frequency:${before + k}`)!);
  const hz = tones.map((c) => c.value);
  // The least coefficient (−1/45) is 220 Hz, the largest (47/45) 880 Hz; equal coefficients, equal pitches.
  expect(hz[0]).toBeCloseTo(220, 6);
  expect(hz[6]).toBeCloseTo(220, 6);
  expect(hz[3]).toBeCloseTo(880, 6);
  expect(hz[1]).toBeCloseTo(hz[5]!, 6);
  expect(hz[1]!).toBeLessThan(hz[2]!);
  expect(hz[2]!).toBeLessThan(hz[3]!);
  for (let k = 1; k < 7; k++) expect(tones[k]!.time - tones[k - 1]!.time).toBeCloseTo(0.3, 6);
});

test('the curve by keyboard: a skip link reaches the drawing, arrows walk a marker along t, + zooms', async ({ page }) => {
  await openApp(page, DEFAULT_HASH);
  await page.getByRole('button', { name: 'Listen', exact: true }).waitFor();
  await page.keyboard.press('Tab');
  await expect(page.getByRole('button', { name: 'Skip to the drawing' })).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(controlPoint(page, 1)).toBeFocused();

  await curve(page).focus();
  const readout = page.locator('[aria-live="polite"]').filter({ hasText: /^t = / });
  await page.keyboard.press('Home');
  // The default polygon Π_c is closed: t runs over [0, 5), and its first point γ(0) is a combination of P1 … P3.
  await expect(readout).toHaveText(/^t = 0, γ\(t\) = \([\d.]+, [\d.−]+\), κ\(t\) = [\d.−]+$/);
  await page.keyboard.press('Shift+ArrowRight');
  await expect(readout).toHaveText(/^t = 1, /);
  await page.keyboard.press('ArrowLeft');
  // A step is an eighth of a span to the nearest sample: 10/81 of a span where a span has 81 samples (M = 3).
  await expect(readout).toHaveText(/^t = 0\.8[5-9]\d*, /);
  await expect(page.locator('.curve-marker circle')).toBeVisible();
  // The selected point did not move: the arrows were the curve's.
  expect(await page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: number[][] } } } }).ripplet.state().design.points[0])).toEqual([0, 0]);

  const transform = () => page.locator('svg[aria-label="Curve editor"] g.data').getAttribute('transform');
  const before = await transform();
  await page.keyboard.press('+');
  await expect.poll(transform).not.toBe(before);
  const zoomed = await transform();
  await page.keyboard.press('Control+ArrowLeft');
  await expect.poll(transform).not.toBe(zoomed);
});

test('the description tree is walked by keyboard, axe finds nothing with it open, and the screen reader’s tree has the names and live regions', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=1&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await page.getByRole('button', { name: 'Describe the mask' }).click();
  const mask = page.getByRole('tree', { name: 'Description of the mask' });
  await expect(mask.getByRole('treeitem').first()).toHaveAccessibleName('Mask: 4 coefficients, dilation M = 2, sum 2');
  await page.getByRole('button', { name: 'Describe', exact: true }).click();
  const tree = page.getByRole('tree', { name: 'Description of the curve' });
  const summary = tree.getByRole('treeitem').first();
  await expect(summary).toHaveAccessibleName(/^Limit curve: closed, (not )?convex, \d+ inflections?, bounding box x from /);
  await summary.focus();
  await page.keyboard.press('ArrowDown');
  const arc = page.locator(':focus');
  await expect(arc).toHaveAccessibleName(/^Arc 1 of \d+: t from /);
  await expect(arc).toHaveAttribute('aria-expanded', 'false');
  await page.keyboard.press('ArrowRight');
  await expect(arc).toHaveAttribute('aria-expanded', 'true');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator(':focus')).toHaveAccessibleName(/^t = [\d.]+: \(/);
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await expect(summary).toBeFocused();
  await page.getByRole('button', { name: 'Data table of the mask' }).click();
  await expect(page.getByRole('table', { name: 'Mask coefficients' }).getByRole('row')).toHaveCount(5);
  await expect(page.getByRole('row', { name: 'a1 3/4 0.75' })).toBeVisible();

  expect(await seriousViolations(page)).toEqual([]);

  // What a screen reader is given: Chromium's accessibility tree, through the DevTools protocol.
  const cdp = await page.context().newCDPSession(page);
  const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: { role?: { value: string }; name?: { value: string }; properties?: { name: string; value: { value: unknown } }[]; ignored: boolean }[] };
  const shown = nodes.filter((n) => !n.ignored);
  const named = (role: string) => shown.filter((n) => n.role?.value === role).map((n) => n.name?.value ?? '');
  expect(named('tree')).toEqual(expect.arrayContaining(['Description of the curve', 'Description of the mask']));
  expect(named('treeitem')).toContain('a0 = 1/4');
  expect(named('button')).toEqual(expect.arrayContaining(['Skip to the drawing', 'Listen', 'Listen to φ', 'Data table of φ']));
  expect(named('image')).toEqual(expect.arrayContaining(['Limit curve', 'Refinable function', 'Mask coefficients']));
  const live = shown.filter((n) => n.properties?.some((p) => p.name === 'live' && p.value.value === 'polite'));
  expect(live.length).toBeGreaterThanOrEqual(2);
  // No unnamed group stands in the tab order where the handles are.
  expect(await page.locator('g.handles').getAttribute('tabindex')).toBeNull();
});

test('after an edit settles, a polite sentence says what changed and what the curve and φ are now', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=2&closed=1&pts=0,0;1,0;1,1;0,1');
  await page.getByRole('button', { name: 'Listen', exact: true }).waitFor();
  await page.getByRole('slider', { name: 'h', exact: true }).fill('1');
  // Chaikin's scheme at h = 1 on the square: a convex curve, φ the quadratic B-spline (≥ 0, C¹).
  await expect(page.locator('[aria-live="polite"]').filter({ hasText: /^h 0\.5 to 1: / })).toHaveText('h 0.5 to 1: curve still convex, 0 inflections; φ ≥ 0; C¹');
});

test('no sentence is said while a point is dragged; one is said when it is let go', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=2&closed=1&pts=0,0;1,0;1,1;0,1');
  await page.getByRole('button', { name: 'Listen', exact: true }).waitFor();
  const sentence = page.locator('[aria-live="polite"]').filter({ hasText: /^polygon changed: / });
  const [x, y] = await centreOf(controlPoint(page, 3));
  const drawn = await curveData(page);
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(x + 8 * i, y + 6 * i);
  // The moved polygon's curve is drawn, and still nothing is said.
  await expect.poll(() => curveData(page)).not.toBe(drawn);
  await expect(sentence).toHaveCount(0);
  await page.mouse.up();
  await expect(sentence).toHaveText(/^polygon changed: curve (still|now) (not )?convex, \d+ inflections?; φ ≥ 0; C[⁰¹²³]$/);
});

test('the Line tool’s ends are in the tab order and move with the arrows, Shift for larger steps, and move nothing else', async ({ page }) => {
  await openApp(page);
  const toggle = page.getByRole('button', { name: 'Line tool', exact: true });
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  const svg = page.locator('svg[aria-label="Curve editor"]');
  await svg.scrollIntoViewIfNeeded();
  const [ax, ay] = await dataToPage(page, [0.8, -0.06]);
  const [bx, by] = await dataToPage(page, [0.8, 1.06]);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move(bx, by, { steps: 6 });
  await page.mouse.up();
  type Line = { from: XY; to: XY };
  const line = () => page.evaluate(() => (window as unknown as { ripplet: { state(): { teach: { shape: { line: Line | null } } } } }).ripplet.state().teach.shape.line);
  await expect.poll(line).not.toBeNull();
  const drawn = (await line())!;

  const start = page.getByRole('button', { name: 'Line start', exact: true });
  const end = page.getByRole('button', { name: 'Line end', exact: true });
  await start.focus();
  await expect(start).toBeFocused();
  // Tab goes from one end to the other: both are tab stops.
  await page.keyboard.press('Tab');
  await expect(end).toBeFocused();
  const centre = async () => {
    const box = (await end.boundingBox())!;
    return [box.x + box.width / 2, box.y + box.height / 2] as const;
  };
  const [x0, y0] = await centre();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await line())!.to[0]).toBeGreaterThan(drawn.to[0]);
  // Two presses of 4 screen pixels each, wherever the view is zoomed; the other end stays.
  await expect.poll(async () => (await centre())[0] - x0).toBeCloseTo(8, 0);
  expect((await line())!.from).toEqual(drawn.from);
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => y0 - (await centre())[1]).toBeCloseTo(40, 0);
  await expect(end).toBeFocused();
  // The keys moved the line only: the design's points and the view are as they were.
  const design = await page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: readonly XY[] } } } }).ripplet.state().design.points);
  expect(design).toEqual([[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]]);
});

for (const { mode, extra, viewport } of [
  { mode: 'Embed', extra: '&embed=1', viewport: { width: 800, height: 450 } },
  { mode: 'Present', extra: '&present=1', viewport: { width: 1280, height: 720 } },
  { mode: 'the page', extra: '', viewport: { width: 390, height: 844 } },
]) {
  test(`in ${mode} at ${viewport.width} px, Speed and Volume are beside Listen, and Escape stops the trace`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await page.addInitScript(installFakeAudio);
    await openApp(page, `${RISING}${extra}`);
    // Embed and Present keep the drawing large: the two controls open from a button beside Listen.
    const toggle = page.getByRole('button', { name: 'Speed and volume', exact: true });
    if (extra !== '') {
      await expect(toggle).toHaveAttribute('aria-expanded', 'false');
      await toggle.click();
      await expect(toggle).toHaveAttribute('aria-expanded', 'true');
    } else {
      await expect(toggle).toBeHidden();
    }
    const speed = page.getByRole('combobox', { name: 'Speed', exact: true });
    const volume = page.getByRole('slider', { name: 'Volume', exact: true });
    await expect(speed).toBeVisible();
    await expect(volume).toBeVisible();
    // Inside the window: reachable without scrolling the frame sideways.
    for (const control of [speed, volume]) {
      const box = (await control.boundingBox())!;
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(viewport.width);
    }
    await speed.selectOption('0.5');
    await volume.fill('30');
    await page.getByRole('button', { name: 'Listen', exact: true }).first().click();
    await expect(page.getByRole('status').filter({ hasText: /^Playing, 8 seconds/ })).toBeAttached();
    // The trace's master gain is the volume chosen.
    const gains = (await audioRecord(page)).calls.filter((c) => c.param === 'gain' && c.method === 'set').map((c) => c.value);
    expect(gains).toContain(0.3);
    await page.keyboard.press('Escape');
    await expect(page.getByRole('status').filter({ hasText: 'Stopped.' })).toBeAttached();
  });
}

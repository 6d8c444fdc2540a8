import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { hashParams, openApp, settled } from './app';
import { allViolations } from './axe';
import { horizontalOverflow } from './layoutChecks';

/**
 * Present as a projector mode: what is drawn stays clear of legends, captions and notices at projector sizes, the
 * figures step as slides, and the Show choice picks the views.
 */

/** For every control point of every editor: what a pointer at its centre would hit ('' when it is the handle). */
async function handleHits(page: Page): Promise<string[]> {
  return page.evaluate(() =>
    [...document.querySelectorAll<SVGCircleElement>('svg.editor-canvas .handle[data-index]')].flatMap((handle) => {
      const box = handle.getBoundingClientRect();
      if (box.width === 0) return [];
      const x = box.x + box.width / 2;
      const y = box.y + box.height / 2;
      const hit = document.elementFromPoint(x, y);
      const editor = handle.closest('svg')!.getAttribute('aria-label');
      if (x < 0 || y < 0 || x > innerWidth || y > innerHeight) return [`${editor} point ${handle.dataset.index} is off the screen`];
      return hit === handle || hit?.closest('.handle') === handle ? [''] : [`${editor} point ${handle.dataset.index} is under ${hit?.className ?? 'nothing'}`];
    }),
  );
}

/** The views drawn now, by accessible name, among the four the Show choice offers (either side). */
async function drawnViews(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const names = ['Curve editor', 'Mask coefficients', 'Refinable function', 'Operator S f'];
    return [...document.querySelectorAll('svg[aria-label]')]
      .filter((svg) => names.some((name) => svg.getAttribute('aria-label')!.startsWith(name)))
      .filter((svg) => {
        const box = svg.getBoundingClientRect();
        return box.width > 40 && box.height > 40 && box.bottom <= innerHeight + 1 && box.right <= innerWidth + 1;
      })
      .map((svg) => svg.getAttribute('aria-label')!);
  });
}

/** Pairs of a drawing and a legend, caption or title strip that cover each other. */
async function coveredDrawings(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const drawings = [...document.querySelectorAll('svg.editor-canvas, .phi-chart svg, .mask-chart svg, .analysis-chart svg')];
    const labels = [...document.querySelectorAll('.editor-legend, .side-caption, .stage-figure, .editor-label, .present-bar')];
    const found: string[] = [];
    for (const drawing of drawings) {
      const a = drawing.getBoundingClientRect();
      if (a.width === 0) continue;
      for (const label of labels) {
        const b = label.getBoundingClientRect();
        if (b.width === 0 || label.contains(drawing)) continue;
        const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (w > 1 && h > 1) found.push(`${drawing.getAttribute('aria-label')} under .${label.className.split(' ').join('.')}`);
      }
    }
    return found;
  });
}

for (const viewport of [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }]) {
  for (const [what, hash] of [['one editor', '#fig=pitolli-2'], ['two editors', '#fig=pitolli-6']] as const) {
    test(`Present at ${viewport.width} × ${viewport.height}, ${what}: every control point is hit at its centre, legends and captions beside the drawings, titles whole`, async ({ page }) => {
      await page.setViewportSize(viewport);
      await openApp(page, `${hash}&present=1`);
      await expect(page.locator('.editor-legend-list li').first()).toBeVisible();
      // Read once the slide is whole: the Listen strip's chunk and the caption arrive after the first frame.
      await expect(page.locator('.nonvisual-strip').first()).toBeAttached();
      await settled(page);
      const hits = await handleHits(page);
      expect(hits.length).toBeGreaterThanOrEqual(what === 'one editor' ? 5 : 10);
      expect(hits.filter((hit) => hit !== '')).toEqual([]);
      expect(await coveredDrawings(page)).toEqual([]);
      expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
      // Panel titles wrap rather than being cut.
      const cut = await page.locator('.editor-label:visible').evaluateAll((labels) => labels.filter((l) => l.scrollWidth > l.clientWidth + 1 || l.scrollHeight > l.clientHeight + 1).length);
      expect(cut).toBe(0);
      const editor = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
      expect(editor.height, 'the drawing keeps a usable height').toBeGreaterThan(0.3 * viewport.height);
    });
  }
}

test('← and →, and Previous figure and Next figure, step through the figures as slides', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '#fig=pitolli-2&present=1');
  await page.locator('body').press('ArrowRight');
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-3');
  await expect(page.getByText('Pitolli Fig. 3 · 3 of 9')).toBeVisible();
  await page.locator('body').press('ArrowLeft');
  await page.locator('body').press('ArrowLeft');
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-1');
  await page.getByRole('button', { name: 'Next figure' }).click();
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-2');
  await page.getByRole('button', { name: 'Previous figure' }).click();
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-1');
});

test('an arrow key on a focused control point moves the point, not the slide', async ({ page }) => {
  await openApp(page, '#fig=pitolli-2&present=1');
  const before = (await hashParams(page)).get('pts');
  await page.locator('svg[aria-label="Curve editor"] .handle[data-index="0"]').focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await hashParams(page)).get('pts')).not.toBe(before);
  expect((await hashParams(page)).get('fig')).toBe('pitolli-2');
});

test('Show projects the chosen views: Figs. 4 and 5 their mask and φ, Fig. 7 its S f, and a choice goes into the link', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 720 });
  await openApp(page, '#fig=pitolli-4&present=1');
  const show = page.getByRole('group', { name: 'Show' });
  await expect(show.getByRole('checkbox', { name: 'Mask' })).toBeChecked();
  await expect(show.getByRole('checkbox', { name: 'φ' })).toBeChecked();
  await expect(show.getByRole('checkbox', { name: 'Curve' })).not.toBeChecked();
  await expect.poll(() => drawnViews(page)).toEqual(['Refinable function', 'Mask coefficients']);
  await show.getByRole('checkbox', { name: 'Curve' }).check();
  await expect.poll(() => drawnViews(page)).toEqual(['Curve editor', 'Refinable function', 'Mask coefficients']);
  await expect.poll(async () => (await hashParams(page)).get('show')).toBe('curve,mask,phi');
  expect(await coveredDrawings(page)).toEqual([]);

  await page.getByRole('button', { name: 'Next figure' }).click();
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-5');
  // A new slide shows what its figure is about again.
  await expect.poll(() => drawnViews(page)).toEqual(['Refinable function', 'Mask coefficients']);
  await page.getByRole('button', { name: 'Next figure' }).click();
  await page.getByRole('button', { name: 'Next figure' }).click();
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-7');
  await expect.poll(async () => (await drawnViews(page)).filter((name) => name.startsWith('Operator S f')).length).toBeGreaterThanOrEqual(1);
  await expect(show.getByRole('checkbox', { name: 'S f' })).toBeChecked();
});

test('a show= link opens presentation mode with those views', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6&present=1&show=curve,phi');
  await expect.poll(() => drawnViews(page)).toEqual(['Curve editor', 'Refinable function', 'Curve editor (right)', 'Refinable function (right)']);
});

const violations = async (page: Page) => (await allViolations(page)).map((v) => `${v.id}: ${v.targets.join(' | ')}`);

for (const [mode, hash] of [['side by side', '#fig=pitolli-6'], ['Present', '#fig=pitolli-6&present=1'], ['Present with the mask and φ', '#fig=pitolli-4&present=1'], ['Embed', '#fig=pitolli-6&embed=1']] as const) {
  const shortcuts = mode === 'side by side';
  test(`axe finds no violation, moderate ones included, in ${mode}${shortcuts ? ', then in its Keyboard shortcuts dialog' : ''}`, async ({ page }) => {
    await openApp(page, hash);
    await expect(page.locator('h1')).toHaveCount(1);
    await expect.poll(() => violations(page)).toEqual([]);
    // The dialog opens on the page just audited: one load for both.
    if (shortcuts) {
      await test.step('axe finds no violation in the Keyboard shortcuts dialog, side by side', async () => {
        await page.locator('body').press('?');
        await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).toBeVisible();
        await expect.poll(() => violations(page)).toEqual([]);
      });
    }
  });
}

import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, openApp, settled } from './app';
import { seriousViolations } from './axe';

async function openFully(page: Page, hash = ''): Promise<void> {
  await openApp(page, hash);
  await expect(page.locator('svg[aria-label="Mask coefficients"] rect').first()).toBeAttached();
  await expect(page.locator('svg[aria-label="Refinable function"] path.phi-line')).toHaveAttribute('d', /^M/);
}

/** Side by side: the default scene beside its B-spline. */
const COMPARED = `${DEFAULT_HASH}&compare=family:bspline,N:2,M:3`;

const views: { name: string; viewport?: { width: number; height: number }; dark?: boolean; hash?: string; open?: (page: Page) => Promise<void> }[] = [
  { name: 'the default page at 1280 × 800' },
  { name: 'the default page on a phone', viewport: { width: 390, height: 844 } },
  { name: 'the default page at 320 px', viewport: { width: 320, height: 640 } },
  { name: 'the default page in dark mode', dark: true },
  { name: 'presentation mode', hash: `${DEFAULT_HASH}&present=1` },
  { name: 'presentation mode in dark mode', hash: `${DEFAULT_HASH}&present=1`, dark: true },
  { name: 'embed mode', hash: `${DEFAULT_HASH}&embed=1`, viewport: { width: 800, height: 450 } },
  { name: 'a custom mask, its bars sliders', hash: '#family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1' },
  { name: 'side by side', hash: COMPARED },
  { name: 'side by side on a phone', hash: COMPARED, viewport: { width: 390, height: 844 } },
  { name: 'side by side in dark mode', hash: COMPARED, dark: true },
  { name: 'side by side in presentation mode, dark', hash: `${COMPARED}&present=1`, dark: true },
  { name: 'side by side in embed mode', hash: `${COMPARED}&embed=1`, viewport: { width: 800, height: 450 } },
  {
    name: 'Fig. 6 with iterations, function mode, the B-basis, the cascade and the curvature comb',
    open: async (page) => {
      await page.getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).click();
      for (const label of ['Show iterations', 'Function mode (S f)', 'Blending B-basis', 'Show cascade', 'Curvature comb']) {
        await page.getByLabel(label, { exact: true }).check();
      }
      await settled(page);
    },
  },
  {
    name: 'Fig. 7 in dark mode',
    dark: true,
    open: async (page) => {
      await page.getByRole('button', { name: 'Pitolli Fig. 7', exact: true }).click();
      await settled(page);
    },
  },
  {
    name: 'the Saved designs dialog',
    open: async (page) => {
      await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
      await expect(page.getByRole('dialog')).toBeVisible();
    },
  },
];

/**
 * The views with a step of their own (open) follow the view they start from in the same page, and the Details
 * column's keyboard check the default page's audit: one load for what needs one.
 */
const startsOf = (view: (typeof views)[number]) => JSON.stringify([view.viewport ?? null, view.dark ?? false, view.hash ?? '']);
const groups = new Map<string, (typeof views)[number][]>();
for (const view of views) groups.set(startsOf(view), [...(groups.get(startsOf(view)) ?? []), view]);

for (const group of groups.values()) {
  const [first] = group;
  const opened = group.filter((view) => view.open !== undefined);
  const keyboard = first!.viewport === undefined && !first!.dark && first!.hash === undefined;
  const title = group.map((view) => view.name).join(', then ');
  test(`axe-core finds no serious or critical violation in ${title}${keyboard ? '; the Details column is a keyboard stop' : ''}`, async ({ page }) => {
    test.setTimeout(30_000 * group.length);
    if (first!.viewport) await page.setViewportSize(first!.viewport);
    if (first!.dark) await page.emulateMedia({ colorScheme: 'dark' });
    await openFully(page, first!.hash);
    for (const view of group.filter((view) => view.open === undefined)) {
      await test.step(view.name, async () => expect(await seriousViolations(page)).toEqual([]));
    }
    if (keyboard) await test.step('the Details column is a keyboard stop and scrolls from the keyboard', () => detailsKeyboardStop(page));
    for (const view of opened) {
      await test.step(view.name, async () => {
        await view.open!(page);
        expect(await seriousViolations(page)).toEqual([]);
      });
    }
  });
}

async function detailsKeyboardStop(page: Page): Promise<void> {
  const details = page.getByRole('complementary', { name: 'Details', exact: true });
  await expect(details).toHaveAttribute('tabindex', '0');
  // Tab from the last control before it (Fit view) lands on it.
  await page.getByRole('button', { name: 'Fit view', exact: true }).focus();
  await page.keyboard.press('Tab');
  await expect(details).toBeFocused();
  const scrolled = () => details.evaluate((node) => node.scrollTop);
  expect(await scrolled()).toBe(0);
  await page.keyboard.press('PageDown');
  await expect.poll(scrolled).toBeGreaterThan(0);
}

test("each chart's text alternative gives what it shows: φ's support and maximum, the mask's values", async ({ page }) => {
  // Chaikin's scheme: φ is the quadratic B-spline, 3/4 at its centre 3/2; the mask is [1, 3, 3, 1] / 4.
  await openFully(page, '#family=pitolli&h=1&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await expect(page.getByRole('img', { name: 'Refinable function' })).toHaveAccessibleDescription('φ has support [0, 3] and maximum 0.75 at x = 1.5.');
  await expect(page.getByRole('img', { name: 'Mask coefficients' })).toHaveAccessibleDescription(
    '4 mask coefficients, dilation M = 2, sum 2: a0 = 1/4, a1 = 3/4, a2 = 3/4, a3 = 1/4.',
  );
  // The alternative follows the drawing: h = 0 gives the box on [1, 2] (its support, from a_1 … a_2), whose maximum 1 is a plateau (at the jumps
  // themselves φ is 1/2, so the plateau's drawn samples start just after 1 and end just before 2).
  await page.getByRole('slider', { name: 'h', exact: true }).fill('0');
  await expect(page.getByRole('img', { name: 'Refinable function' })).toHaveAccessibleDescription(/^φ has support \[1, 2\] and maximum 1 on \[1\.00\d*, 1\.99\d*\]\.$/);
});

/** The focus ring's colour on a focused element, and the colour of the ground it is drawn on. */
async function ringAndGround(page: Page): Promise<{ what: string; ring: string; ground: string; width: number; visible: boolean }> {
  return page.evaluate(() => {
    const focused = document.activeElement as HTMLElement | SVGElement;
    const ring = focused.matches('.handle') ? focused.closest('svg')!.querySelector('.handle-ring')! : focused;
    const style = getComputedStyle(ring);
    const isHandle = ring !== focused;
    // The ring is drawn outside the element (outline-offset, or around the dot): its ground is the first painted
    // background behind the element.
    let ground = 'rgb(255, 255, 255)';
    for (let node: Element | null = focused.parentElement; node !== null; node = node.parentElement) {
      const background = getComputedStyle(node).backgroundColor;
      if (background !== 'rgba(0, 0, 0, 0)' && background !== 'transparent') {
        ground = background;
        break;
      }
    }
    return {
      what: `${focused.tagName} ${focused.getAttribute('aria-label') ?? focused.textContent?.trim().slice(0, 20)}`,
      ring: isHandle ? style.stroke : style.outlineColor,
      ground,
      width: parseFloat(isHandle ? style.strokeWidth : style.outlineWidth),
      visible: isHandle ? style.visibility === 'visible' : style.outlineStyle !== 'none',
    };
  });
}

function contrast(a: string, b: string): number {
  const luminance = (rgb: string) => {
    const [r, g, bl] = (rgb.match(/[\d.]+/g) ?? []).slice(0, 3).map((v) => {
      const c = Number(v) / 255;
      return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
    }) as [number, number, number];
    return 0.2126 * r + 0.7152 * g + 0.0722 * bl;
  };
  const [high, low] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (high + 0.05) / (low + 0.05);
}

for (const dark of [false, true]) {
  test(`the focus ring has at least 3 : 1 contrast on every ground it is drawn on${dark ? ', in dark mode' : ''}`, async ({ page }) => {
    if (dark) await page.emulateMedia({ colorScheme: 'dark' });
    // A link that cannot be read raises an error notice, so that its Dismiss button is focused on its own ground.
    await openApp(page, '#family=nope');
    await expect(page.getByRole('alert')).toContainText('was not opened');
    await page.getByRole('button', { name: 'Pitolli Fig. 4', exact: true }).click();
    const targets = [
      page.getByRole('button', { name: 'Export JSON', exact: true }),
      page.getByRole('slider', { name: 'h', exact: true }),
      page.getByRole('combobox', { name: 'Scheme' }),
      page.getByRole('button', { name: 'Fit view', exact: true }),
      page.locator('svg[aria-label="Curve editor"] .handle').first(),
      page.getByRole('complementary', { name: 'Details', exact: true }),
      page.getByRole('button', { name: 'Pitolli Fig. 1', exact: true }),
      page.getByRole('button', { name: 'Close figure', exact: true }),
      page.getByRole('alert').getByRole('button', { name: 'Dismiss' }),
    ];
    for (const target of targets) {
      // Focus as from the keyboard: the browser shows the ring (:focus-visible) after a key press.
      await page.keyboard.press('Shift');
      await target.focus();
      const found = await ringAndGround(page);
      expect(found.visible, `${found.what} shows a focus ring`).toBe(true);
      expect(found.width, `${found.what}'s ring is at least 2 px wide`).toBeGreaterThanOrEqual(2);
      expect(contrast(found.ring, found.ground), `${found.what}: ${found.ring} on ${found.ground}`).toBeGreaterThanOrEqual(3);
    }
  });
}

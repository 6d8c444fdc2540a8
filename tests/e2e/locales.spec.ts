import fs from 'node:fs';
import path from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, settled } from './app';
import { controlBoxes, horizontalOverflow } from './layoutChecks';
import { imageDir } from './imageDir';
import { seriousViolations } from './axe';

const SHIPPED = ['it', 'es', 'fr'] as const;
const LINK = DEFAULT_HASH.slice(1);

/** Every message a locale's catalog holds (the quoted values of src/i18n/<tag>/*.ts), read as text. */
function catalogTexts(tag: string): string[] {
  const dir = path.resolve('src/i18n', tag);
  return fs.readdirSync(dir).filter((file) => file.endsWith('.ts') && file !== 'index.ts').flatMap((file) => {
    const source = fs.readFileSync(path.join(dir, file), 'utf8');
    return [...source.matchAll(/:\s*'((?:[^'\\]|\\.)*)'/g)].map((m) => m[1]!.replace(/\\(.)/g, '$1'));
  });
}

const words = (text: string): string[] => text.replace(/\{\w+\}/g, ' ').toLowerCase().match(/\p{L}[\p{L}'’-]*\p{L}/gu) ?? [];

/**
 * The words that would give English away in `tag`: every word of the English catalog (and of the papers' English
 * captions) that the locale's own catalog never uses. "Ripplet", "B-spline", "Editor" in Italian: not on the list.
 */
function englishOnly(tag: string): Set<string> {
  const english = [...catalogTexts('en'), ...fs.readdirSync('src/state/figures').flatMap((file) => [...fs.readFileSync(path.join('src/state/figures', file), 'utf8').matchAll(/(?:title|caption): '((?:[^'\\]|\\.)*)'/g)].map((m) => m[1]!))];
  const own = new Set(catalogTexts(tag).flatMap(words));
  return new Set(english.flatMap(words).filter((word) => word.length >= 3 && !own.has(word)));
}

/** The page's visible text and the names and tooltips of its elements, each with where it was found. */
async function shownStrings(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const visible = (element: Element): boolean => {
      if (element.closest('[hidden], [aria-hidden="true"], .visually-hidden-never')) return false;
      const style = getComputedStyle(element);
      return style.display !== 'none' && style.visibility !== 'hidden';
    };
    const found: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node !== null; node = walker.nextNode()) {
      const parent = node.parentElement;
      const text = node.textContent?.trim() ?? '';
      // The papers' own English, shown on purpose (Show original), carries lang="en".
      if (text === '' || parent === null || !visible(parent) || parent.closest('[lang="en"], script, style, noscript, kbd, code, pre, textarea')) continue;
      found.push(`text: ${text}`);
    }
    for (const element of document.body.querySelectorAll('[aria-label], [title], [placeholder], [aria-valuetext]')) {
      if (element.closest('[hidden]')) continue;
      for (const name of ['aria-label', 'title', 'placeholder', 'aria-valuetext']) {
        const value = element.getAttribute(name);
        if (value) found.push(`${name}: ${value}`);
      }
    }
    found.push(`document title: ${document.title}`);
    return found;
  });
}

async function englishLeft(page: Page, tag: string): Promise<string[]> {
  const giveaway = englishOnly(tag);
  return (await shownStrings(page))
    .filter((text) => words(text.slice(text.indexOf(':') + 1)).some((word) => giveaway.has(word)));
}

/** A message of a locale's catalog, read from its source (the buttons are found by the names the user sees). */
function message(tag: string, key: string): string {
  for (const file of fs.readdirSync(path.resolve('src/i18n', tag))) {
    const source = fs.readFileSync(path.resolve('src/i18n', tag, file), 'utf8');
    const found = source.match(new RegExp(`'${key.replace(/\./g, '\\.')}':\\s*'((?:[^'\\\\]|\\\\.)*)'`));
    if (found) return found[1]!.replace(/\\(.)/g, '$1');
  }
  throw new Error(`no message ${key} in ${tag}`);
}

/** Clicks a toolbar button, through the More menu when the toolbar folds it away. */
async function toolbarButton(page: Page, tag: string, key: string): Promise<void> {
  const button = page.getByRole('button', { name: message(tag, key), exact: true });
  if (!(await button.isVisible())) await page.getByRole('button', { name: message(tag, 'toolbar.more'), exact: true }).click();
  await button.click();
}

/** Opens the app at lang=tag and waits for the curve and the details panels. */
async function openIn(page: Page, tag: string, extra = ''): Promise<void> {
  // A fresh load each time: a new hash alone on an open page is an edit of its link, not a start.
  await page.goto('about:blank');
  await page.goto(`./#${LINK}&lang=${tag}${extra}`);
  await expect(page.locator('.editor svg path.curve').first()).toHaveAttribute('d', /^M/);
  await expect(page.locator('html')).toHaveAttribute('lang', tag);
}

for (const tag of SHIPPED) {
  test.describe(`lang=${tag}`, () => {
    test.use({ viewport: { width: 1280, height: 900 } });

    test('the whole page speaks it: text, names and tooltips, with Properties, a figure and the shortcuts dialog open, and in presentation mode', async ({ page }) => {
      test.setTimeout(60_000);
      await openIn(page, tag);
      await expect(page.locator('.properties .properties-title')).toBeVisible();
      await page.getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).first().click();
      await expect(page.locator('.figure-caption')).toBeVisible();
      await settled(page);
      expect(await englishLeft(page, tag)).toEqual([]);
      // The caption is translated, and the paper's English is one click away.
      const caption = page.locator('.figure-caption');
      const translated = await caption.textContent();
      await page.locator('.figure-original').click();
      await expect(caption).toHaveAttribute('lang', 'en');
      await expect(caption).toContainText('The C⁰-curves');
      await page.locator('.figure-original').click();
      await expect(caption).toHaveText(translated!);

      await page.locator('body').press('?');
      await expect(page.locator('dialog.shortcuts-dialog')).toBeVisible();
      expect(await englishLeft(page, tag)).toEqual([]);

      await test.step('presentation mode speaks it too', async () => {
        await openIn(page, tag, '&present=1');
        await settled(page);
        expect(await englishLeft(page, tag)).toEqual([]);
      });
    });

    test('an error notice (a bad link), a warning, the Points table and the export dialogs speak it too', async ({ page }) => {
      // A link whose h is not a number: the error names the field, in the locale's words.
      await page.goto('about:blank');
      await page.goto(`./#family=pitolli&h=NaN&N=2&M=3&pts=0,0;1,0;1,1;0,1&lang=${tag}`);
      await expect(page.getByRole('alert')).toContainText('NaN');
      await expect(page.locator('html')).toHaveAttribute('lang', tag);
      expect(await englishLeft(page, tag)).toEqual([]);
      // Another: a level out of range, with the design's own reader.
      await page.goto('about:blank');
      await page.goto(`./#family=pitolli&h=0.5&N=2&M=3&level=13&pts=0,0;1,0;1,1;0,1&lang=${tag}`);
      await expect(page.getByRole('alert')).toContainText('13');
      expect(await englishLeft(page, tag)).toEqual([]);
      // A figure the link names that does not exist: the design opens, with a warning.
      await openIn(page, tag, '&fig=nope');
      await expect(page.locator('.notice-warning')).toContainText('nope');
      // Every card open: the Points table among them.
      const closed = page.locator('.fold-toggle[aria-expanded="false"]');
      for (let n = await closed.count(); n > 0; n = await closed.count()) await closed.first().click();
      await expect(page.locator('.points-table')).toBeVisible();
      await settled(page);
      expect(await englishLeft(page, tag)).toEqual([]);

      await toolbarButton(page, tag, 'exportCurve.button');
      const exportDialog = page.getByRole('dialog', { name: message(tag, 'exportCurve.title') });
      await expect(exportDialog).toBeVisible();
      await expect(exportDialog.locator('.curve-export-line')).toHaveText(/\d/, { timeout: 20_000 });
      expect(await englishLeft(page, tag)).toEqual([]);
      await page.keyboard.press('Escape');
      await expect(exportDialog).toBeHidden();

      await toolbarButton(page, tag, 'toolbar.savedDesigns');
      await expect(page.getByRole('dialog')).toBeVisible();
      expect(await englishLeft(page, tag)).toEqual([]);
    });

    test("the core's and the parameters' refusals speak it, and running text writes the locale's decimal mark", async ({ page }) => {
      const pts = 'pts=0,0;1,0;1,1;0,1';
      // A parameter out of its range, a GPP h under its bound (the core's own check) and a custom mask that breaks
      // the sum rule: each refusal names its numbers, in the locale's words.
      for (const [link, shown] of [['family=pitolli&h=0.5&N=99&M=3', '99'], ['family=gpp&m=3&h=1.5', '1,5'], ['family=custom&M=2&a=1,1,1', 'a_1']] as const) {
        await page.goto('about:blank');
        await page.goto(`./#${link}&${pts}&lang=${tag}`);
        await expect(page.getByRole('alert')).toContainText(shown);
        await expect(page.locator('html')).toHaveAttribute('lang', tag);
        expect(await englishLeft(page, tag), link).toEqual([]);
      }
      await openIn(page, tag);
      await settled(page);
      // φ's heading, its axes and the Properties card: 0,5, never 0.5 (an input's value and the link keep '.').
      const phi = page.locator('.phi-chart');
      await expect(phi).toContainText('h = 0,5');
      expect(await phi.textContent()).not.toMatch(/\d\.\d/);
      await expect(page.locator('.properties')).not.toContainText(/\d\.\d/);
    });
  });
}

for (const tag of SHIPPED) {
  test(`lang=${tag} at 390 and 1280 px: axe finds no serious violation with the curve's description tree and table open`, async ({ page }) => {
    test.setTimeout(120_000);
    for (const width of [390, 1280]) {
      await test.step(`at ${width} px`, async () => {
        await page.setViewportSize({ width, height: 844 });
        await openIn(page, tag);
        await page.getByRole('button', { name: message(tag, 'nonvisual.describe'), exact: true }).first().click();
        const tree = page.getByRole('tree').first();
        await expect(tree.getByRole('treeitem').first()).toBeVisible();
        await tree.getByRole('treeitem').first().focus();
        await page.keyboard.press('ArrowRight');
        await page.getByRole('button', { name: message(tag, 'nonvisual.table'), exact: true }).first().click();
        await expect(page.locator('.nonvisual-table').first()).toBeVisible();
        await settled(page);
        expect(await seriousViolations(page)).toEqual([]);
        expect(await englishLeft(page, tag)).toEqual([]);
      });
    }
  });
}

test.describe('in a browser set to French', () => {
  test.use({ locale: 'fr-FR' });

  test('the browser languages choose the locale, and lang= wins over them', async ({ page }) => {
    await page.goto('./');
    await expect(page.locator('html')).toHaveAttribute('lang', 'fr');
    await expect(page.getByRole('button', { name: 'Annuler', exact: true }).first()).toBeAttached();
    await page.goto('about:blank');
    await openIn(page, 'it');
  });
});

test('the check finds English when it is there', async ({ page }) => {
  await page.goto(`./#${LINK}`);
  await expect(page.locator('.editor svg path.curve').first()).toHaveAttribute('d', /^M/);
  expect((await englishLeft(page, 'it')).length).toBeGreaterThan(10);
});

test.describe('the pseudo-locale at 390 px', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test('no control overflows its box or the page', async ({ page }) => {
    await page.goto(`./#${LINK}&lang=x-pseudo`);
    await expect(page.locator('.editor svg path.curve').first()).toHaveAttribute('d', /^M/);
    await settled(page);
    // The longer strings are on the page.
    await expect(page.locator('button:visible', { hasText: '~' }).first()).toBeVisible();
    expect(await horizontalOverflow(page), 'the page is wider than the window').toBeLessThanOrEqual(0);
    const boxes = await controlBoxes(page);
    expect(boxes.length).toBeGreaterThan(20);
    expect(boxes.filter((box) => box.x < -0.5 || box.x + box.width > 390.5).map((box) => box.name)).toEqual([]);
    const clipped = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('button, select, label, .notice-text, h2, h3')]
        .filter((element) => !element.closest('[hidden], .skip-links') && element.getClientRects().length > 0 && getComputedStyle(element).overflow !== 'visible' && element.scrollWidth > element.clientWidth + 1)
        .map((element) => `${element.tagName.toLowerCase()} "${element.textContent?.trim().slice(0, 40)}"`),
    );
    expect(clipped).toEqual([]);
  });
});

for (const tag of [...SHIPPED, 'x-pseudo']) {
  test(`lang=${tag} embedded at 800 × 450 and 560 × 315: the Listen strip and the legend do not overlap`, async ({ page }) => {
    for (const viewport of [{ width: 800, height: 450 }, { width: 560, height: 315 }]) {
      await test.step(`at ${viewport.width} × ${viewport.height}`, async () => {
        await page.setViewportSize(viewport);
        // A fresh load at each size: a new hash alone on an open page is an edit of its link, not a start.
        await page.goto('about:blank');
        await page.goto(`./#${LINK}&lang=${tag}&embed=1`);
        await expect(page.locator('.editor svg path.curve').first()).toHaveAttribute('d', /^M/);
        await expect(page.locator('.editor .nonvisual-strip button').first()).toBeVisible();
        await settled(page);
        const overlaps = await page.evaluate(() => {
          const boxes = (selector: string) => [...document.querySelectorAll<HTMLElement>(selector)].filter((e) => e.getClientRects().length > 0).map((e) => ({ text: e.textContent?.trim() ?? '', box: e.getBoundingClientRect() }));
          const meet = (a: DOMRect, b: DOMRect) => a.left < b.right - 0.5 && b.left < a.right - 0.5 && a.top < b.bottom - 0.5 && b.top < a.bottom - 0.5;
          const legend = boxes('.editor .editor-legend li, .editor .editor-legend li span');
          return boxes('.editor .nonvisual-strip button').flatMap((button) => legend.filter((item) => meet(button.box, item.box)).map((item) => `${button.text} over ${item.text}`));
        });
        expect(overlaps).toEqual([]);
      });
    }
  });
}

test.describe('screenshots in Italian', () => {
  test('the page, a phone and Present', async ({ page }) => {
    test.setTimeout(120_000);
    const dir = imageDir('i18n/');
    await page.setViewportSize({ width: 1280, height: 900 });
    await openIn(page, 'it');
    await page.getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).first().click();
    await settled(page);
    await page.screenshot({ path: `${dir}it-page.png`, fullPage: true });
    await page.setViewportSize({ width: 390, height: 844 });
    await openIn(page, 'it');
    await settled(page);
    await page.screenshot({ path: `${dir}it-phone-390.png`, fullPage: true });
    await page.setViewportSize({ width: 1280, height: 720 });
    await openIn(page, 'it', '&present=1');
    await settled(page);
    await page.screenshot({ path: `${dir}it-present.png` });
    await page.setViewportSize({ width: 800, height: 450 });
    await openIn(page, 'it', '&embed=1');
    await settled(page);
    await page.screenshot({ path: `${dir}it-embed.png` });
    await page.setViewportSize({ width: 820, height: 1180 });
    await openIn(page, 'it');
    await settled(page);
    await page.screenshot({ path: `${dir}it-tablet-820.png` });
    await page.setViewportSize({ width: 390, height: 844 });
    await openIn(page, 'x-pseudo');
    await settled(page);
    await page.screenshot({ path: `${dir}pseudo-phone-390.png`, fullPage: true });
  });
});

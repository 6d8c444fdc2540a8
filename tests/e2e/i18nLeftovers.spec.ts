import fs from 'node:fs';
import path from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, settled } from './app';
import { imageDir } from './imageDir';
import { BUILTIN_LESSONS } from '../../src/state/course/builtin/index';

// The notices that src/state, src/worker and the core's refusals compose (a bad link, a damaged lesson file, a
// worker failure, a refused edit), in each shipped locale and the pseudo-locale: no English word is left in them.

const TAGS = ['it', 'es', 'fr', 'x-pseudo'] as const;
const LINK = DEFAULT_HASH.slice(1);
const POINTS = 'closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

/** The English of the built-in lessons (src/state/course/builtin): the words a lesson could give away. */
function lessonEnglish(): string[] {
  const dir = path.resolve('src/state/course/builtin');
  return fs.readdirSync(dir).flatMap((file) => [...fs.readFileSync(path.join(dir, file), 'utf8').matchAll(/(?:title|summary|text): '((?:[^'\\]|\\.)*)'|hints: \[((?:'(?:[^'\\]|\\.)*',? ?)+)\]/g)].map((m) => m[1] ?? m[2]!));
}

/** The quoted values of src/i18n/<tag>/*.ts. */
function catalogTexts(tag: string): string[] {
  const dir = path.resolve('src/i18n', tag);
  return fs.readdirSync(dir).filter((file) => file.endsWith('.ts') && file !== 'index.ts').flatMap((file) => {
    const source = fs.readFileSync(path.join(dir, file), 'utf8');
    return [...source.matchAll(/:\s*(['"])((?:(?!\1)[^\\]|\\.)*)\1/g)].map((m) => m[2]!.replace(/\\(.)/g, '$1'));
  });
}

const words = (text: string): string[] => text.replace(/\{\w+\}/g, ' ').toLowerCase().match(/\p{L}[\p{L}'’-]*\p{L}/gu) ?? [];

/**
 * The words that give English away in `tag`: the English catalog's words of three letters or more that the locale's
 * own catalog never uses. The pseudo-locale accents every a, e, i, o, u, c, n and y, so any such word of English
 * that still has one of them was never through the catalog.
 */
function giveaways(tag: string): Set<string> {
  const english = [...catalogTexts('en'), ...lessonEnglish()].flatMap(words).filter((word) => word.length >= 3);
  if (tag === 'x-pseudo') return new Set(english.filter((word) => /[aeioucny]/.test(word)));
  const own = new Set(catalogTexts(tag).flatMap(words));
  return new Set(english.filter((word) => !own.has(word)));
}

/** The English words left in each text, as "text ← words". */
function englishIn(texts: readonly string[], tag: string): string[] {
  const giveaway = giveaways(tag);
  return texts.flatMap((text) => {
    // Quoted user input (a file's name, a typed expression) is the user's, in any language; fn='s preset names and
    // a file's keys ("steps[2].task: …") are the link's and the file format's words, the same in every language.
    const own = text
      .replace(/\$[^$\n]+\$/g, ' ')
      .replace(/'[^']*'|‘[^’]*’|«[^»]*»|“[^”]*”|"[^"]*"/g, ' ')
      .replace(/\b(paper10|abs|step|sin|ramp)\b/g, ' ')
      .replace(/\b(format|title|summary|steps|text|cite|state|task|checks|hints)(\[\d+\]|\.\w+)*: /g, ' ');
    const left = words(own).filter((word) => giveaway.has(word));
    return left.length === 0 ? [] : [`${text} ← ${left.join(', ')}`];
  });
}

/** The texts of the notices on the page now (alerts and status lines). */
async function noticeTexts(page: Page): Promise<string[]> {
  return page.locator('.notice-text').evaluateAll((nodes) => nodes.map((node) => node.textContent?.trim() ?? '').filter((text) => text !== ''));
}

async function open(page: Page, hash: string): Promise<void> {
  await page.goto('about:blank');
  await page.goto(`./#${hash}`);
  await expect(page.locator('.editor svg path.curve').first()).toHaveAttribute('d', /^M/);
}

/** Waits for a notice other than those in `before`, and gives its text. */
async function newNotice(page: Page, before: readonly string[]): Promise<string> {
  await expect.poll(async () => (await noticeTexts(page)).filter((text) => !before.includes(text)).length).toBeGreaterThan(0);
  return (await noticeTexts(page)).find((text) => !before.includes(text))!;
}

type Ripplet = { crashWorker(): void };

/** Provokes each notice in turn and gives their texts. */
async function provoke(page: Page, tag: string): Promise<Record<string, string>> {
  const said: Record<string, string> = {};
  // A link that lacks a custom mask's coefficients: the missing key is named with what it is.
  await open(page, `family=custom&M=2&${POINTS}&lang=${tag}`);
  said.linkMissingKey = await newNotice(page, []);
  // A link whose f(x) the parser refuses.
  await open(page, `${LINK}&fn=foo(x)&lang=${tag}`);
  said.linkExpression = await newNotice(page, []);
  await settled(page);

  // A damaged lesson file, and one that is not JSON (Import lesson's input is there once the list was opened).
  await page.locator('button.lessons-button').click();
  await expect(page.locator('input.course-import-input')).toHaveCount(1);
  await page.keyboard.press('Escape');
  let before = await noticeTexts(page);
  await page.locator('input.course-import-input').setInputFiles({ name: 'lesson.json', mimeType: 'application/json', buffer: Buffer.from('{"format":"ripplet-lesson/1","title":5,"steps":[]}') });
  said.lessonDamaged = await newNotice(page, before);
  before = await noticeTexts(page);
  await page.locator('input.course-import-input').setInputFiles({ name: 'notes.json', mimeType: 'application/json', buffer: Buffer.from('not json at all') });
  said.lessonNotJson = await newNotice(page, before);

  // A refused edit: text in the number box beside N.
  before = await noticeTexts(page);
  const box = page.locator('.param[data-param="N"] input[type="number"]').first();
  await box.fill('');
  await box.pressSequentially('abc');
  await box.press('Enter');
  said.refusedEdit = await newNotice(page, before);

  // The worker fails: it is replaced, and the page says so.
  before = await noticeTexts(page);
  await page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.crashWorker());
  await page.locator('.editor svg .handle[data-index="0"]').first().focus();
  await page.keyboard.press('Shift+ArrowUp');
  said.workerFailed = await newNotice(page, before);
  return said;
}

test('the check finds English in these notices when the page is in English', async ({ page }) => {
  const said = await provoke(page, 'en');
  for (const [what, text] of Object.entries(said)) expect(englishIn([text], 'it'), what).not.toEqual([]);
  expect(englishIn(Object.values(said), 'x-pseudo').length).toBe(Object.keys(said).length);
});

for (const tag of TAGS) {
  test(`lang=${tag}: a bad link, a damaged lesson file, a refused edit and a worker failure are said without English`, async ({ page }) => {
    const said = await provoke(page, tag);
    expect(Object.keys(said)).toHaveLength(6);
    expect(englishIn(Object.values(said), tag)).toEqual([]);
  });
}

const LESSONS = ['h-and-phi', 'dilation-smoothness', 'shape-preservation', 'blending-bbasis'] as const satisfies readonly (keyof typeof BUILTIN_LESSONS)[];

/** The lesson player's text at each step of a built-in lesson (each opened by its link), with every hint asked for. */
async function lessonTexts(page: Page, id: keyof typeof BUILTIN_LESSONS, tag: string): Promise<string[]> {
  const texts: string[] = [];
  for (let step = 1; step <= BUILTIN_LESSONS[id].steps.length; step++) {
    await open(page, `lesson=${id}&step=${step}&lang=${tag}`);
    const player = page.locator('.course-player');
    await expect(player.locator('.course-step-title')).toHaveText(tag === 'en' ? BUILTIN_LESSONS[id].steps[step - 1]!.title : /\S/);
    const hint = player.locator('button.course-hint');
    // As many presses as the step has hints, each one waited for: a press read as enabled before the last one
    // was drawn would wait on a disabled button.
    const hints = BUILTIN_LESSONS[id].steps[step - 1]!.task?.hints.length ?? 0;
    for (let k = 1; k <= hints; k++) {
      await hint.click();
      await expect(player.locator('.course-hints > li')).toHaveCount(k);
    }
    if (hints > 0) await expect(hint).toBeDisabled();
    texts.push(await player.locator('.course-lesson-title, .course-step-title, .course-text, .course-task-text, .course-details, .course-hints, .course-actions').evaluateAll((nodes) => nodes.map((node) => (node as HTMLElement).innerText).join('\n')));
  }
  return texts;
}

test('the check finds English in a built-in lesson when the page is in English', async ({ page }) => {
  const texts = await lessonTexts(page, 'h-and-phi', 'en');
  expect(texts).toHaveLength(4);
  for (const text of texts) expect(englishIn([text], 'it')).not.toEqual([]);
});

// Each locale walks one lesson, each lesson is walked in one locale: the page's chrome around a lesson (the player,
// the checks' details) is the same for all four, and tests/unit/i18n/locales.test.ts holds every lesson's every text
// to its translation in every locale.
TAGS.forEach((tag, i) => {
  const id = LESSONS[i % LESSONS.length]!;
  test(`lang=${tag}: every step of the built-in lesson ${id}, with its hints and checks, is said without English`, async ({ page }) => {
    // Every step in turn, with each hint asked for: on a busy machine this is longer than one check.
    test.slow();
    const texts = await lessonTexts(page, id, tag);
    expect(texts.length).toBeGreaterThanOrEqual(3);
    expect(englishIn(texts, tag)).toEqual([]);
  });
});

test.describe('screenshots in the pseudo-locale', () => {
  test('a phone at 390 px and Embed at 800 × 450, with notices shown: nothing overflows', async ({ page }) => {
    test.setTimeout(90_000);
    const dir = imageDir('i18n/');
    await page.setViewportSize({ width: 390, height: 844 });
    await open(page, `family=custom&M=2&${POINTS}&lang=x-pseudo`);
    await newNotice(page, []);
    await settled(page);
    await page.screenshot({ path: `${dir}pseudo-leftovers-phone-390.png`, fullPage: true });
    const wide = (width: number) => page.evaluate((w) => document.documentElement.scrollWidth > w + 0.5, width);
    expect(await wide(390)).toBe(false);
    expect(englishIn(await noticeTexts(page), 'x-pseudo')).toEqual([]);

    await page.setViewportSize({ width: 800, height: 450 });
    await open(page, `${LINK}&fn=foo(x)&lang=x-pseudo&embed=1`);
    await newNotice(page, []);
    await settled(page);
    await page.screenshot({ path: `${dir}pseudo-leftovers-embed-800.png` });
    expect(await wide(800)).toBe(false);
    expect(englishIn(await noticeTexts(page), 'x-pseudo')).toEqual([]);
  });

  test('a lesson on a phone, the four-point scheme on a tablet and Present: nothing overflows', async ({ page }) => {
    test.setTimeout(90_000);
    const dir = imageDir('i18n/');
    const wide = (width: number) => page.evaluate((w) => document.documentElement.scrollWidth > w + 0.5, width);
    await page.setViewportSize({ width: 390, height: 844 });
    await open(page, 'lesson=h-and-phi&lang=x-pseudo');
    await page.locator('.course-player button.course-hint').click();
    await settled(page);
    // The maths is drawn as maths, not accented.
    await expect(page.locator('.course-player .course-text math').first()).toBeVisible();
    await page.screenshot({ path: `${dir}pseudo-lesson-phone-390.png`, fullPage: true });
    expect(await wide(390)).toBe(false);

    await page.setViewportSize({ width: 820, height: 1180 });
    await open(page, `family=fourpoint&w=0.0625&${POINTS}&lang=it`);
    // Properties is folded on a tablet: open it.
    const fold = page.locator('.panel.properties .fold-toggle');
    if ((await fold.getAttribute('aria-expanded')) === 'false') await fold.click();
    await page.locator('.properties .properties-formula').scrollIntoViewIfNeeded();
    await settled(page);
    await page.screenshot({ path: `${dir}it-fourpoint-tablet-820.png`, fullPage: true });
    expect(await wide(820)).toBe(false);
    await expect(page.locator('.param[data-param="w"] .param-note')).toHaveText(/^C¹ dimostrata per/);
    await expect(page.locator('.properties .formula-name')).toHaveText('schema a quattro punti di Dyn–Levin–Gregory (1987)');

    await page.setViewportSize({ width: 1280, height: 720 });
    await open(page, `family=fourpoint&w=0.0625&${POINTS}&lang=x-pseudo&present=1`);
    await settled(page);
    await page.screenshot({ path: `${dir}pseudo-fourpoint-present-1280.png` });
    expect(await wide(1280)).toBe(false);
  });
});

import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';

// The worker's page is kept from test to test (keptPage.ts): what one test leaves must not reach the next.
test.describe.configure({ mode: 'serial' });

let first: Page | undefined;

async function leftovers(page: Page): Promise<Record<string, unknown>> {
  return page.evaluate(async () => ({
    local: localStorage.getItem('left'),
    session: sessionStorage.getItem('left'),
    cookie: document.cookie,
    databases: (await indexedDB.databases()).map((database) => database.name),
    caches: await caches.keys(),
    history: history.length,
    hovered: document.querySelectorAll(':hover').length,
  }));
}

test('a test leaves storage, a smaller window and a hovered page behind', async ({ page }) => {
  await openApp(page);
  await page.setViewportSize({ width: 500, height: 600 });
  await page.evaluate(async () => {
    localStorage.setItem('left', 'behind');
    sessionStorage.setItem('left', 'behind');
    document.cookie = 'left=behind; max-age=3600';
    await new Promise((resolve) => { indexedDB.open('left-behind').onsuccess = resolve; });
    await (await caches.open('left-behind')).put('left', new Response('behind'));
    history.pushState(null, '', '#left-behind');
  });
  await page.mouse.move(250, 300);
  expect(await leftovers(page)).toMatchObject({ local: 'behind', session: 'behind', cookie: 'left=behind', caches: ['left-behind'] });
  first = page;
});

test('the next test on the kept page finds none of it', async ({ page }) => {
  expect(page, 'the worker kept its page').toBe(first);
  expect(page.url()).toBe('about:blank');
  expect(page.viewportSize()).toEqual({ width: 1280, height: 800 });
  await openApp(page);
  const found = await leftovers(page);
  expect(found).toEqual({ local: null, session: null, cookie: '', databases: [], caches: [], history: expect.any(Number), hovered: 0 });
});

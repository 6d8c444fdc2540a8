import { test, expect } from './fixtures';
import { openApp } from './app';
import { allViolations } from './axe';

for (const hash of ['#fig=pitolli-6', '#fig=pitolli-6&present=1', '#fig=pitolli-4&present=1', '#fig=pitolli-6&embed=1', '#fig=pitolli-7&present=1']) {
  test(`axe finds nothing at ${hash}`, async ({ page }) => {
    await openApp(page, hash);
    await expect.poll(async () => (await allViolations(page)).map((v) => `${v.id}: ${v.targets.join(' | ')}`)).toEqual([]);
  });
}

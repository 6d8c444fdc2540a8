import type { Page } from '@playwright/test';

/** What a pointer or a finger can activate: every control, link and focusable box. */
const TARGETS = 'button, input:not([type="hidden"]), select, textarea, a[href], summary, [role="button"], [role="slider"], [role="checkbox"], [tabindex]:not([tabindex="-1"])';

/**
 * The visible targets under 24 × 24 px that WCAG 2.2's 2.5.8 does not excuse. An undersized target is excused
 * only by spacing: a 24 px circle about its centre meets no other target, nor the circle of another undersized one.
 * A target is visible when it has a box wider than the 1 px of a visually hidden element and is not hidden.
 */
export async function smallTargets(page: Page): Promise<string[]> {
  return page.evaluate((selector) => {
    const boxes: { name: string; r: DOMRect }[] = [];
    for (const element of document.querySelectorAll<HTMLElement | SVGElement>(selector)) {
      if (element.closest('[hidden], [inert]') || getComputedStyle(element).visibility !== 'visible') continue;
      const r = element.getBoundingClientRect();
      if (r.width <= 1 || r.height <= 1) continue;
      const label = element.getAttribute('aria-label') ?? element.textContent?.trim().slice(0, 30) ?? '';
      boxes.push({ name: `${element.tagName.toLowerCase()}${element.className ? `.${String(element.className.toString()).split(' ')[0]}` : ''} "${label}"`, r });
    }
    const small = (r: DOMRect) => r.width < 24 - 0.01 || r.height < 24 - 0.01;
    const centre = (r: DOMRect) => [r.x + r.width / 2, r.y + r.height / 2] as const;
    const distanceToRect = ([x, y]: readonly [number, number], r: DOMRect) =>
      Math.hypot(Math.max(r.left - x, 0, x - r.right), Math.max(r.top - y, 0, y - r.bottom));
    const found: string[] = [];
    for (const a of boxes) {
      if (!small(a.r)) continue;
      const c = centre(a.r);
      const crowded = boxes.some((b) => b !== a && (distanceToRect(c, b.r) < 12 || (small(b.r) && Math.hypot(c[0] - centre(b.r)[0], c[1] - centre(b.r)[1]) < 24)));
      if (crowded) found.push(`${a.name} ${a.r.width.toFixed(1)} × ${a.r.height.toFixed(1)} px`);
    }
    return found;
  }, TARGETS);
}

/**
 * Visible text under 12 px: each text node's element by its computed font size and, in an SVG scaled by its
 * viewBox, by the size it is drawn at.
 */
export async function smallText(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const found = new Set<string>();
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node !== null; node = walker.nextNode()) {
      const element = node.parentElement;
      if (!node.textContent?.trim() || element === null || element.closest('[hidden], title, desc, style, script, option')) continue;
      if (element.getClientRects().length === 0 || getComputedStyle(element).visibility !== 'visible') continue;
      const r = element.getBoundingClientRect();
      if (r.width <= 1 || r.height <= 1) continue;
      let size = parseFloat(getComputedStyle(element).fontSize);
      if (element instanceof SVGGraphicsElement) {
        const m = element.getScreenCTM();
        if (m !== null) size *= Math.sqrt(Math.abs(m.a * m.d - m.b * m.c));
      }
      if (size < 12 - 0.01) found.add(`${element.tagName.toLowerCase()}.${String(element.className.toString())} "${node.textContent.trim().slice(0, 20)}" ${size.toFixed(1)} px`);
    }
    return [...found];
  });
}

/** Every box other than the page that scrolls its content, with its size: the page's own scroll boxes. */
export async function scrollBoxes(page: Page): Promise<{ name: string; width: number; height: number }[]> {
  return page.evaluate(() => {
    const found: { name: string; width: number; height: number }[] = [];
    for (const element of document.body.querySelectorAll<HTMLElement>('*')) {
      const style = getComputedStyle(element);
      const scrolls = (overflow: string) => overflow === 'auto' || overflow === 'scroll';
      const tall = scrolls(style.overflowY) && element.scrollHeight > element.clientHeight + 1;
      const wide = scrolls(style.overflowX) && element.scrollWidth > element.clientWidth + 1;
      if (tall || wide) found.push({ name: `${element.tagName.toLowerCase()}.${element.className}`, width: element.clientWidth, height: element.clientHeight });
    }
    return found;
  });
}

/** Opens every collapsible card that is closed, so that what is in them is measured too. */
export async function openEveryCard(page: Page): Promise<void> {
  const closed = page.locator('.fold-toggle[aria-expanded="false"]');
  for (let n = await closed.count(); n > 0; n = await closed.count()) await closed.first().click();
}

import type { Locator, Page } from '@playwright/test';

export interface Box {
  readonly name: string;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Viewports of the layout's done-when: phone, large phone, tablet, laptop and desktop widths. */
export const WIDTHS = [
  { width: 320, height: 640 },
  { width: 390, height: 844 },
  { width: 820, height: 1180 },
  { width: 1280, height: 800 },
  { width: 1920, height: 1080 },
] as const;

/** Whether the page can be scrolled sideways: the document is wider than the window. */
export async function horizontalOverflow(page: Page): Promise<number> {
  return page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
}

/**
 * Every visible control on the page (buttons, fields, selects, links, the editor's handles) and every chart, as page
 * boxes with a name to report. Invisible ones (hidden, display: none, visually hidden 1 px boxes) are left out.
 */
export async function controlBoxes(page: Page): Promise<Box[]> {
  return page.evaluate(() => {
    const selector = 'button, input, select, textarea, a[href], [role="button"], [role="slider"], svg[role="img"]';
    const boxes: { name: string; x: number; y: number; width: number; height: number }[] = [];
    for (const element of document.querySelectorAll<HTMLElement | SVGElement>(selector)) {
      if (element.closest('[hidden]') || (element instanceof SVGElement && element.closest('svg[role="img"]') !== element && element.closest('svg[role="img"]'))) continue;
      const style = getComputedStyle(element);
      if (style.visibility !== 'visible' || style.display === 'none') continue;
      // The editor's handles count by their dot and ring (the ring's radius about the point), not by the
      // invisible hit circle around them.
      let r = element.getBoundingClientRect();
      if (element.matches('.handle')) {
        const ring = parseFloat(getComputedStyle(element.closest('svg')!.querySelector('.handle-ring')!).r);
        r = new DOMRect(r.x + r.width / 2 - ring, r.y + r.height / 2 - ring, 2 * ring, 2 * ring);
      }
      // A control scrolled out of a column that scrolls on its own is out of sight, not under its neighbour: count
      // only the part its scrolling ancestors show.
      for (let up = element.parentElement; up; up = up.parentElement) {
        if (!/(auto|scroll|hidden|clip)/.test(getComputedStyle(up).overflowY) || up === document.body || up === document.documentElement) continue;
        const c = up.getBoundingClientRect();
        const left = Math.max(r.left, c.left);
        const top = Math.max(r.top, c.top);
        r = new DOMRect(left, top, Math.min(r.right, c.right) - left, Math.min(r.bottom, c.bottom) - top);
      }
      if (r.width <= 1 || r.height <= 1) continue;
      const name = element.getAttribute('aria-label') ?? element.textContent?.trim().slice(0, 30) ?? element.tagName;
      boxes.push({ name: `${element.tagName.toLowerCase()} "${name}"`, x: r.x + scrollX, y: r.y + scrollY, width: r.width, height: r.height });
    }
    return boxes;
  });
}

/** The pairs of boxes that overlap by more than a hair (a shared border is not an overlap). */
export function overlaps(boxes: readonly Box[], slack = 0.5): string[] {
  const found: string[] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!;
      const b = boxes[j]!;
      const w = Math.min(a.x + a.width, b.x + b.width) - Math.max(a.x, b.x);
      const h = Math.min(a.y + a.height, b.y + b.height) - Math.max(a.y, b.y);
      if (w > slack && h > slack) found.push(`${a.name} overlaps ${b.name}`);
    }
  }
  return found;
}

/**
 * Scrolls the element into view and returns the point at its centre (or at the given share of its width), after
 * checking that this point is inside the window and that the element itself, not something drawn over it, is what
 * a pointer there would hit.
 */
export async function reachablePoint(locator: Locator, along = 0.5): Promise<{ x: number; y: number; hit: boolean }> {
  await locator.scrollIntoViewIfNeeded();
  return locator.evaluate((element, share) => {
    const r = element.getBoundingClientRect();
    const x = r.x + r.width * share;
    const y = r.y + r.height / 2;
    const inside = x >= 0 && y >= 0 && x <= innerWidth && y <= innerHeight;
    const top = document.elementFromPoint(x, y);
    return { x, y, hit: inside && top !== null && (top === element || element.contains(top)) };
  }, along);
}

/** The elements other than the page itself that scroll their content: boxes whose content is taller or wider. */
export async function nestedScrollBoxes(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const found: string[] = [];
    for (const element of document.body.querySelectorAll<HTMLElement>('*')) {
      const style = getComputedStyle(element);
      const scrolls = (overflow: string) => overflow === 'auto' || overflow === 'scroll';
      const tall = scrolls(style.overflowY) && element.scrollHeight > element.clientHeight + 1;
      const wide = scrolls(style.overflowX) && element.scrollWidth > element.clientWidth + 1;
      if (tall || wide) found.push(`${element.tagName.toLowerCase()}.${element.className} (${element.getAttribute('aria-label') ?? ''})`);
    }
    return found;
  });
}

/** A point on the editor's background (no handle, no curve under it) that is inside the window. */
export async function backgroundPoint(page: Page, share: number): Promise<{ x: number; y: number }> {
  const editor = page.locator('svg.editor-canvas');
  await editor.scrollIntoViewIfNeeded();
  return editor.evaluate((svg, wanted) => {
    const r = svg.getBoundingClientRect();
    const x = r.x + r.width / 2;
    const y = Math.min(r.y + r.height * wanted, innerHeight - 20);
    const top = document.elementFromPoint(x, y);
    if (top !== svg) throw new Error(`the point (${x}, ${y}) is not on the editor's background but on ${top?.tagName}`);
    return { x, y };
  }, share);
}

import type { Locator, Page } from '@playwright/test';
import type { XY } from './app';

/** The phone and the tablet the touch specs run on, as Playwright context options. */
export const TOUCH_DEVICES = [
  { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true, hasTouch: true },
  { viewport: { width: 820, height: 1180 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
] as const;

/**
 * One touch gesture through Chromium's own input pipeline (CDP `Input.dispatchTouchEvent`), the path a finger takes:
 * the browser hit-tests, applies `touch-action`, may take the touch for a scroll and cancel its pointer. Each finger
 * goes down at `from[i]`, moves by `by[i]` in `steps` equal moves, and all are lifted. Playwright's mouse and
 * synthetic PointerEvents skip all of that, so they prove nothing about touch.
 */
export async function touchGesture(page: Page, from: readonly XY[], by: readonly XY[], steps = 10): Promise<void> {
  const at = (i: number) => from.map(([x, y], id): XY => [x + (by[id]![0] * i) / steps, y + (by[id]![1] * i) / steps]);
  await touchFrames(page, Array.from({ length: steps + 1 }, (_, i) => at(i)));
}

/**
 * Touch as a list of frames, each the fingers down at that moment (finger i keeps touch id i): a frame with more
 * fingers than the last puts the new ones down, one with as many moves them, and all are lifted after the last.
 */
export async function touchFrames(page: Page, frames: readonly (readonly XY[])[]): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  let down = 0;
  for (const frame of frames) {
    const touchPoints = frame.map(([x, y], id) => ({ id, x, y }));
    await cdp.send('Input.dispatchTouchEvent', { type: frame.length > down ? 'touchStart' : 'touchMove', touchPoints });
    down = frame.length;
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
}

/** A pen stroke (CDP mouse events with pointerType 'pen'): pressed at `from`, moved by `by` in steps, lifted. */
export async function penStroke(page: Page, from: XY, by: XY, steps = 10): Promise<void> {
  const cdp = await page.context().newCDPSession(page);
  const send = (type: 'mousePressed' | 'mouseMoved' | 'mouseReleased', i: number) =>
    cdp.send('Input.dispatchMouseEvent', {
      type, x: from[0] + (by[0] * i) / steps, y: from[1] + (by[1] * i) / steps, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1,
      clickCount: 1, pointerType: 'pen', force: 0.5,
    });
  await send('mousePressed', 0);
  for (let i = 1; i <= steps; i++) await send('mouseMoved', i);
  await send('mouseReleased', steps);
  await cdp.detach();
}

/** Counts, from the page's start, the pointer events of each type and pointerType, and the range inputs' values. */
export async function recordInput(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const log = { counts: {} as Record<string, number>, values: [] as string[] };
    (window as unknown as { touchLog: typeof log }).touchLog = log;
    for (const type of ['pointerdown', 'pointermove', 'pointerup', 'pointercancel']) {
      addEventListener(type, (event) => {
        const key = `${type}:${(event as PointerEvent).pointerType}`;
        log.counts[key] = (log.counts[key] ?? 0) + 1;
      }, true);
    }
    addEventListener('input', (event) => {
      if (event.target instanceof HTMLInputElement && event.target.type === 'range') log.values.push(event.target.value);
    }, true);
  });
}

export interface InputLog {
  readonly counts: Record<string, number>;
  readonly values: string[];
}

/** What recordInput has counted so far. */
export const inputLog = (page: Page): Promise<InputLog> =>
  page.evaluate(() => structuredClone((window as unknown as { touchLog: InputLog }).touchLog));

/** The count of one event type for one pointer type. */
export const count = (log: InputLog, type: string, pointerType = 'touch'): number => log.counts[`${type}:${pointerType}`] ?? 0;

export const scrollY = (page: Page): Promise<number> => page.evaluate(() => window.scrollY);

/** The centre of an element, in the viewport, once it is scrolled to the middle of the screen; throws if it is covered. */
export async function centreOnScreen(locator: Locator): Promise<XY> {
  return locator.evaluate((element) => {
    element.scrollIntoView({ block: 'center', inline: 'center' });
    const r = element.getBoundingClientRect();
    const [x, y] = [r.x + r.width / 2, r.y + r.height / 2];
    const top = document.elementFromPoint(x, y);
    if (top === null || !(top === element || element.contains(top))) throw new Error(`(${x}, ${y}) is covered by ${top?.tagName}.${top?.getAttribute('class')}`);
    return [x, y] as const;
  });
}

/** A handle's centre in its svg's pixels (its cx, cy): where the drawing shows the point, whatever the page's scroll. */
export async function handleCentre(handle: Locator): Promise<XY> {
  return handle.evaluate((circle) => [Number(circle.getAttribute('cx')), Number(circle.getAttribute('cy'))] as const);
}

/**
 * A point on the editor's empty background with `room` px of it free around it horizontally and `rise` px free
 * above (on screen), as far from the handles as it can find: a finger there touches the drawing, not a point.
 */
export async function emptySpot(editor: Locator, room: number, rise: number): Promise<XY> {
  await editor.evaluate((svg) => svg.scrollIntoView({ block: 'center' }));
  return editor.evaluate((svg, [room, rise]) => {
    const r = svg.getBoundingClientRect();
    const handles = [...svg.querySelectorAll('.handle')].map((h) => h.getBoundingClientRect());
    const free = (x: number, y: number) => document.elementFromPoint(x, y) === svg;
    let best: { x: number; y: number; d: number } | null = null;
    for (let y = Math.max(r.y, rise + 10); y < Math.min(r.bottom, innerHeight - 10); y += 8) {
      for (let x = r.x + room; x < r.right - room; x += 8) {
        if (!free(x, y) || !free(x - room, y) || !free(x + room, y)) continue;
        const d = Math.min(...handles.map((h) => Math.hypot(h.x + h.width / 2 - x, h.y + h.height / 2 - y)));
        if (best === null || d > best.d) best = { x, y, d };
      }
    }
    if (best === null) throw new Error('no empty spot on the editor');
    return [best.x, best.y] as const;
  }, [room, rise] as const);
}

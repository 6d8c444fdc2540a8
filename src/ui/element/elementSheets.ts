import css from './element.css?inline';

/**
 * The palette's custom properties are declared on :root (variables.css), which a shadow root does not have:
 * there they go on :host, the dark palette's :root:not([data-theme='light']) included (an export forces light
 * on the app's own page, never on an element).
 */
export function shadowCss(text: string): string {
  return text.replace(/:root:not\(\[data-theme=(['"])light\1\]\)/g, ':host').replace(/:root\b/g, ':host');
}

let shared: CSSStyleSheet | null = null;

/**
 * The element's sheets: one constructed sheet of the app's styles, shared by every element on the page, then
 * its own. Constructed sheets need no <style> element, so a page whose CSP forbids inline styles keeps them.
 */
export function elementSheets(own: string): CSSStyleSheet[] {
  if (shared === null) {
    shared = new CSSStyleSheet();
    shared.replaceSync(shadowCss(css));
  }
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(own);
  return [shared, sheet];
}

/** Replaces an element's own sheet (the second of elementSheets'). */
export function replaceOwnSheet(sheets: readonly CSSStyleSheet[], own: string): void {
  sheets[1]?.replaceSync(own);
}

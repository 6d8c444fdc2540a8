import { t } from '../../i18n/catalog';

/**
 * The page's first tab stops, shown when focused: to the drawing (its first control point, or the curve), to φ and
 * the mask, and to the figures. Buttons, not links: the address's hash is the design's.
 */
export function createSkipLinks(
  app: HTMLElement,
  targets: { readonly editor: HTMLElement; readonly side: HTMLElement; readonly lessons: { readonly gallery: HTMLElement } },
): HTMLElement {
  const doc = app.ownerDocument;
  const nav = doc.createElement('nav');
  nav.className = 'skip-links';
  nav.setAttribute('aria-label', t('nonvisual.skip.nav'));
  const skip = (label: string, target: () => HTMLElement | SVGElement | null): void => {
    const button = doc.createElement('button');
    button.type = 'button';
    button.className = 'skip-link';
    button.textContent = label;
    button.addEventListener('click', () => target()?.focus());
    nav.append(button);
  };
  skip(t('nonvisual.skip.drawing'), () => targets.editor.querySelector<SVGElement>('.handle') ?? targets.editor.querySelector<SVGElement>('path.curve[tabindex]'));
  skip(t('nonvisual.skip.details'), () => targets.side.querySelector<SVGElement>('.phi-chart svg[tabindex]') ?? targets.side);
  // The Figures card's first open control: a figure, or its heading's toggle while the card is closed.
  skip(t('nonvisual.skip.figures'), () => {
    const figure = targets.lessons.gallery.querySelector<HTMLElement>('.figure-button');
    return figure !== null && figure.getClientRects().length > 0 ? figure : targets.lessons.gallery.querySelector<HTMLElement>('button');
  });
  app.prepend(nav);
  return nav;
}

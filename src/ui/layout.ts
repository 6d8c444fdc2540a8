import { foldCard } from './fold';
import { watchScrollEdges } from './scrollEdges';
import { t } from '../i18n/catalog';

/** The page's regions; each view draws into one of them. */
export interface Layout {
  /** The page's root: the view modes (present, embed) are attributes on it. */
  readonly app: HTMLElement;
  readonly toolbar: HTMLElement;
  readonly controls: HTMLElement;
  /** The drawing area: the editor, and under or beside it the open figure's caption and legend. */
  readonly stage: HTMLElement;
  readonly editor: HTMLElement;
  /** Where the open figure's title, parts, caption and legend go: next to the drawing, in every mode. */
  readonly figure: HTMLElement;
  /** The Details column: φ, the mask and the properties; a scroll box on wide screens, so it takes focus. */
  readonly side: HTMLElement;
  readonly phi: HTMLElement;
  readonly mask: HTMLElement;
  readonly properties: HTMLElement;
  /** Side by side: the second editor with its own sliders, φ, mask and properties (ui/compare/); empty otherwise. */
  readonly compare: HTMLElement;
  readonly notices: HTMLElement;
  /** The first-visit hints, across the header under the toolbar, where they take nothing from the editor. */
  readonly hints: HTMLElement;
  /** The designer's cards after the teaching panels: the Points table and Video. */
  readonly tools: HTMLElement;
  /** The teaching panels under the editor: figures and iterations, function mode and B-basis, shape checks. */
  readonly lessons: { readonly gallery: HTMLElement; readonly analysis: HTMLElement; readonly shape: HTMLElement };
}

export const APP_NAME = 'Ripplet';

/**
 * Builds the page inside root. The document order is the reading order of a phone: the editor, the sliders, φ and
 * the mask, then the rest; wider screens place the same regions in columns (layout.css), so nothing moves in the
 * DOM when the window is resized or a mode changes.
 */
export function createLayout(root: HTMLElement): Layout {
  const doc = root.ownerDocument;
  const element = <K extends keyof HTMLElementTagNameMap>(tag: K, className: string, parent: HTMLElement) => {
    const node = doc.createElement(tag);
    node.className = className;
    parent.append(node);
    return node;
  };
  const region = (tag: 'section' | 'aside' | 'div', className: string, label: string, parent: HTMLElement) => {
    const node = element(tag, className, parent);
    node.setAttribute('aria-label', label);
    return node;
  };

  root.replaceChildren();
  const app = element('div', 'app', root);

  const header = element('header', 'app-header', app);
  const title = element('div', 'app-title', header);
  element('h1', 'app-name', title).textContent = APP_NAME;
  element('p', 'app-intro', title).textContent = t('layout.intro');
  const toolbar = region('div', 'toolbar', t('layout.toolbar'), header);
  toolbar.setAttribute('role', 'toolbar');
  const hints = element('div', 'app-hints', header);

  const notices = element('div', 'notices', app);

  const main = element('main', 'app-main', app);
  const stage = element('div', 'stage', main);
  const editor = region('section', 'editor', t('layout.editor'), stage);
  const figure = element('div', 'stage-figure', stage);
  const controls = region('section', 'panel controls', t('layout.controls'), main);
  // The charts' sections stay unnamed: their SVGs carry the names, and a second name holding the same words would
  // make a label lookup ambiguous.
  const side = region('aside', 'side', t('layout.details'), main);
  // A scroll box must be reachable from the keyboard, or its lower half cannot be read without a mouse.
  side.tabIndex = 0;
  const phi = element('section', 'panel chart phi-chart', side);
  const mask = element('section', 'panel chart mask-chart', side);
  const properties = region('section', 'panel properties', t('layout.properties'), side);
  foldCard(properties, t('layout.properties'), { headingClass: 'properties-title', closedWhenNarrow: true });
  // After the first editor's regions, so that a phone reads the second editor, its sliders and charts after them.
  const compare = element('div', 'second-side', main);
  compare.hidden = true;

  const teaching = region('section', 'lessons', t('layout.teaching'), app);
  // Their headings stand from the start: the cards are as tall before their code arrives as they will be closed.
  const lesson = (className: string, title: string): HTMLElement => {
    const node = element('div', `lesson ${className}`, teaching);
    foldCard(node, title, { headingClass: 'lesson-title', closedWhenNarrow: true });
    return node;
  };
  const lessons = {
    gallery: lesson('lesson-gallery', t('layout.figures')),
    analysis: lesson('lesson-analysis', t('layout.analysis')),
    shape: lesson('lesson-shape', t('layout.shape')),
  };
  const tools = region('section', 'designer-tools', t('layout.tools'), app);

  watchScrollEdges([controls, side]);

  return { app, toolbar, controls, stage, editor, figure, side, phi, mask, properties, compare, notices, hints, tools, lessons };
}

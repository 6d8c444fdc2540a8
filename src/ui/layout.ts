/** The page's regions; each view draws into one of them. */
export interface Layout {
  readonly toolbar: HTMLElement;
  readonly controls: HTMLElement;
  readonly editor: HTMLElement;
  readonly phi: HTMLElement;
  readonly mask: HTMLElement;
  readonly properties: HTMLElement;
  readonly notices: HTMLElement;
  /** The first-visit hints, across the header under the toolbar, where they take nothing from the editor. */
  readonly hints: HTMLElement;
  /** The designer's cards after the teaching panels: the Points table and Video. */
  readonly tools: HTMLElement;
  /** The teaching panels under the editor: figures and iterations, function mode and B-basis, shape checks. */
  readonly lessons: { readonly gallery: HTMLElement; readonly analysis: HTMLElement; readonly shape: HTMLElement };
}

export const APP_NAME = 'Ripplet';
export const INTRODUCTION =
  'Drag the control points, change h, and watch the curve, the refinable function φ and the mask follow.';

/** Builds the page inside root: a header, the controls, the editor (the largest region) and a side column. */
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
  element('p', 'app-intro', title).textContent = INTRODUCTION;
  const toolbar = region('div', 'toolbar', 'Toolbar', header);
  toolbar.setAttribute('role', 'toolbar');
  const hints = element('div', 'app-hints', header);

  const notices = element('div', 'notices', app);

  const main = element('main', 'app-main', app);
  const controls = region('section', 'panel controls', 'Controls', main);
  const editor = region('section', 'editor', 'Editor', main);
  // The charts' sections stay unnamed: their SVGs carry the names, and a second name holding the same words would
  // make a label lookup ambiguous.
  const side = region('aside', 'side', 'Details', main);
  const phi = element('section', 'panel chart phi-chart', side);
  const mask = element('section', 'panel chart mask-chart', side);
  const properties = region('section', 'panel properties', 'Properties', side);

  const teaching = region('section', 'lessons', 'Teaching', app);
  const lessons = {
    gallery: element('div', 'lesson lesson-gallery', teaching),
    analysis: element('div', 'lesson lesson-analysis', teaching),
    shape: element('div', 'lesson lesson-shape', teaching),
  };
  const tools = region('section', 'designer-tools', 'Design tools', app);

  return { toolbar, controls, editor, phi, mask, properties, notices, hints, tools, lessons };
}

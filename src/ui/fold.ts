import { uniqueId } from './dom';

/** The one-column layout (layout.css): where the page is long, and the less-used cards start closed. */
const ONE_COLUMN = '(max-width: 899.98px)';

export interface FoldOptions {
  /** The heading's class, for the card's own look (lesson-title, properties-title, …). */
  readonly headingClass: string;
  /** Whether the card starts closed in the one-column layout; on a wide screen every card starts open. */
  readonly closedWhenNarrow: boolean;
}

/**
 * Makes a card collapsible, as the accordion pattern has it: its heading holds a button with aria-expanded, and
 * while it is closed everything in the card but the heading is not shown (fold.css), including what a lazy view
 * puts in later. Whether it is open is the page's view state alone, for this visit: it is neither in the design
 * nor in the link.
 */
export function foldCard(card: HTMLElement, title: string, options: FoldOptions): HTMLButtonElement {
  const doc = card.ownerDocument;
  if (card.id === '') card.id = uniqueId('card');
  card.classList.add('fold');
  const heading = doc.createElement('h2');
  heading.className = `fold-head ${options.headingClass}`;
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'fold-toggle';
  button.textContent = title;
  button.setAttribute('aria-controls', card.id);
  heading.append(button);
  card.prepend(heading);
  const setOpen = (open: boolean): void => {
    card.toggleAttribute('data-folded', !open);
    button.setAttribute('aria-expanded', String(open));
  };
  const narrow = doc.defaultView?.matchMedia(ONE_COLUMN).matches ?? false;
  setOpen(!(narrow && options.closedWhenNarrow));
  button.addEventListener('click', () => setOpen(card.hasAttribute('data-folded')));
  return button;
}

import { select } from 'd3-selection';
import { FIGURES, figureById, figureLabel, type Figure } from '../../state/figures';
import { closeFigureActions, type FigureAction } from '../../state/figures/actions';
import type { OverlaySpec } from '../../state/teach/lessons';
import type { View } from '../view';
import { block, textButton } from '../dom';
import type { TeachContext } from './context';
import { setScriptedText } from '../format/scripts';
import { setFlag } from '../draw/domWrites';
import { t } from '../../i18n/catalog';
import { figureCaption, figureTitle, partName } from '../format/figureText';

/** The name a figure's button shows, e.g. "Pitolli Fig. 4". */
export function figureName(figure: Figure): string {
  return figureLabel(figure.id);
}

const capitalised = (text: string): string => text.charAt(0).toUpperCase() + text.slice(1);

/** The figure gallery: one button per figure of the two papers; the open figure's panels, caption and legend. */
export function createGallery(container: HTMLElement, context: TeachContext): View {
  const send = (actions: readonly FigureAction[], event?: Event): void => {
    for (const action of actions) context.dispatch(action, event);
  };
  // One action: the figure's design is one undo step, and it is framed in the editor.
  const open = (figure: Figure, part: number, event: Event): void => {
    context.dispatch({ type: 'figures/open', figure: figure.id, part }, event);
    context.editor.requestFit();
  };
  const list = block(container, 'figure-list');
  list.setAttribute('role', 'group');
  list.setAttribute('aria-label', t('teach.gallery.figuresOfThePapers'));
  const buttons = FIGURES.map((figure) => {
    const button = textButton(list, figureName(figure), 'figure-button', (event) => open(figure, 0, event));
    button.title = figureTitle(figure);
    return button;
  });

  const shown = block(context.figureSlot ?? container, 'figure-shown');
  shown.hidden = true;
  // h2: the figure stands right under the page's h1, before any panel's heading.
  const title = shown.ownerDocument.createElement('h2');
  title.className = 'figure-title';
  shown.append(title);
  const parts = block(shown, 'figure-parts');
  const caption = block(shown, 'figure-caption', 'p');
  // The caption in the page's language, with the paper's English one click away.
  const original = textButton(shown, t('teach.gallery.showOriginal'), 'figure-original', () => {
    showOriginal = !showOriginal;
    drawCaption();
  });
  original.title = t('teach.gallery.originalTitle');
  caption.after(original);
  let showOriginal = false;
  let captioned: Figure | null = null;
  function drawCaption(): void {
    if (captioned === null) return;
    const translated = figureCaption(captioned);
    const english = showOriginal && translated !== captioned.caption;
    setScriptedText(caption, english ? captioned.caption : translated);
    if (english) caption.lang = 'en';
    else caption.removeAttribute('lang');
    original.hidden = translated === captioned.caption;
    original.textContent = t(english ? 'teach.gallery.showTranslation' : 'teach.gallery.showOriginal');
  }
  const legend = block(shown, 'figure-legend', 'ul');
  legend.setAttribute('aria-label', t('teach.gallery.legend'));
  textButton(shown, t('teach.gallery.closeFigure'), 'figure-close', (event) => send(closeFigureActions(), event));

  let drawnFigure: string | null | undefined;
  let drawnPart = -1;

  function drawFigure(figure: Figure, part: number): void {
    setScriptedText(title, `${figureName(figure)}: ${figureTitle(figure)}`);
    captioned = figure;
    drawCaption();
    select(parts)
      .selectAll<HTMLButtonElement, number>('button')
      .data(figure.parts.length > 1 ? figure.parts.map((_, index) => index) : [])
      .join((enter) => enter.append('button').attr('type', 'button').attr('class', 'figure-part'))
      .text((index) => capitalised(partName(figure.parts[index]!.name)))
      .attr('aria-pressed', (index) => String(index === part))
      .on('click', (event: MouseEvent, index) => open(figure, index, event));
    select(legend)
      .selectAll<HTMLLIElement, OverlaySpec>('li')
      .data(figure.parts[part]?.overlays ?? [])
      .join((enter) => {
        const item = enter.append('li');
        item.append('svg').attr('aria-hidden', 'true').attr('viewBox', '0 0 28 8').append('line').attr('x1', 1).attr('x2', 27).attr('y1', 4).attr('y2', 4);
        item.append('span');
        return item;
      })
      .call((item) => item.select('line').attr('class', (d) => `overlay-line overlay-overlay line-${d.style} weight-${d.weight}`))
      .call((item) => item.select('span').text((d) => d.label));
  }

  return {
    render(state) {
      const { figure: id, part } = state.teach.lessons;
      if (id === drawnFigure && part === drawnPart) return;
      drawnFigure = id;
      drawnPart = part;
      const figure = id === null ? null : figureById(id);
      buttons.forEach((button, index) => button.setAttribute('aria-pressed', String(FIGURES[index]!.id === id)));
      setFlag(shown, 'hidden', figure === null);
      if (figure !== null) drawFigure(figure, part);
    },
  };
}

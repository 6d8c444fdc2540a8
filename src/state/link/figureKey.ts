import { FIGURES, figureById, figureFromKey, figureKey as keyOf, type FigurePart } from '../figures';
import { figureSides } from '../compare/figures';
import { primaryDesign } from '../compare/side';
import type { AppState } from '../types';
import { closeFigureActions, figureTeachActions } from '../figures/actions';
import { quoted } from '../messages';
import type { ExtraKey } from './extraKey';
import { readError, readOk } from './read';
import { t } from '../../i18n/catalog';

const FIGURE_ID = /^[a-z0-9-]{1,40}(\/[a-z0-9-]{1,40})?$/;
const KNOWN = `${FIGURES[0]!.id} … ${FIGURES[FIGURES.length - 1]!.id}`;

/** fig=pitolli-4, fig=pitolli-6/right: a figure of the papers, with its caption, overlays and panels. */
export const figureKey: ExtraKey<string> = {
  read: (text) => (FIGURE_ID.test(text) ? readOk(text) : readError(t('refuse.link.fig', { text: quoted(text) }))),
  write: (value) => value,
  current(state) {
    const { figure, part } = state.teach.lessons;
    if (figure === null) return undefined;
    const found = figureById(figure);
    // The left panel of a left/right figure opened alone, in one editor.
    if (part === 0 && state.design.compare === undefined && found !== null && figureSides(found) !== null) return `${figure}/left`;
    return keyOf(figure, part);
  },
  open(value, state) {
    if (value === undefined) return { actions: state.teach.lessons.figure === null ? [] : closeFigureActions() };
    const found = figureFromKey(value);
    if (found === null) return { actions: [], warning: t('link.noFigure', { value, known: KNOWN }) };
    return { actions: figureTeachActions(found.figure, found.part) };
  },
  design(value) {
    const found = figureFromKey(value);
    if (found === null) return { ok: false, error: t('link.noFigureDesign', { value, known: KNOWN }) };
    const { design } = found.figure.parts[found.part]!;
    // fig=…/left names the left panel alone: its design without the right panel's scheme beside it.
    return { ok: true, design: value.endsWith('/left') ? primaryDesign(design) : design };
  },
};

/** The part of a figure now shown, or null: what it sets needs no view key of its own in the link. */
export function shownPart(state: AppState): FigurePart | null {
  const { figure, part } = state.teach.lessons;
  return figure === null ? null : (figureById(figure)?.parts[part] ?? null);
}

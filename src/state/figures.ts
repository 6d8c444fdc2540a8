import { sideBySideFigure } from './compare/figures';
import { GPP_FIGURES } from './figures/gpp';
import { PITOLLI_FIGURES } from './figures/pitolli';
import type { Figure } from './figures/figure';
import { t } from '../i18n/catalog';

export type { AnalysisSetup, Figure, FigurePart } from './figures/figure';

/** Every figure of both papers, in the papers' order; a left/right figure opens side by side (compare/figures.ts). */
export const FIGURES: readonly Figure[] = [...PITOLLI_FIGURES, ...GPP_FIGURES].map(sideBySideFigure);

/** The figure with this id, or null when there is none. */
export function figureById(id: string): Figure | null {
  return FIGURES.find((figure) => figure.id === id) ?? null;
}

/** The link value of a figure's part: the id, with `/part` for any part after the first. */
export function figureKey(figure: string, part: number): string {
  const found = figureById(figure);
  const name = found?.parts[part]?.name;
  return part === 0 || name === undefined ? figure : `${figure}/${name}`;
}

/** The figure and part a link value names, or null when the value names none. */
export function figureFromKey(key: string): { readonly figure: Figure; readonly part: number } | null {
  const [id = '', partName] = key.split('/');
  const figure = figureById(id);
  if (figure === null) return null;
  if (partName === undefined) return { figure, part: 0 };
  const part = figure.parts.findIndex((p) => p.name === partName);
  return part < 0 ? null : { figure, part };
}

/** The name a figure goes by in the page's language, e.g. "Pitolli Fig. 4" or "GPP Fig. 1"; the id itself when there is no such figure. */
export function figureLabel(id: string): string {
  const figure = figureById(id);
  if (figure === null) return id;
  return t('figure.label', { paper: figure.paper === 'Pitolli' ? 'Pitolli' : 'GPP', number: String(figure.number) });
}

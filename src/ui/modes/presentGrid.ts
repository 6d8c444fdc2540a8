import type { ShowView } from '../../state/view/show';

/** The presentation grid's tracks and areas (present.css names the areas of each region). */
export interface PresentGrid {
  readonly columns: string;
  readonly rows: string;
  readonly areas: string;
}

const SIDEBAR = 'clamp(14rem, 24vw, 22rem)';
const FIGURE_COLUMN = 'clamp(11rem, 20vw, 19rem)';
const row = (cells: readonly string[]): string => `"${cells.join(' ')}"`;

/**
 * Where each region stands in presentation mode. One editor: the chosen views in a row, the figure's caption and
 * legend under them, the bar and sliders beside. Two: the left views over the right's, each side's views stacked
 * in its column with its caption and sliders under them, the figure in a column of its own at the left. Captions
 * and legends thus always sit beside the drawings, never on them.
 */
export function presentGrid(views: readonly ShowView[], twoSides: boolean, figureOpen: boolean, lessonOpen = false): PresentGrid {
  if (!twoSides) {
    const cells = views.map((view) => `l-${view}`);
    const span = views.map(() => 'fig');
    // A lesson playing stands in the sidebar, under the presentation bar and over the sliders.
    const lesson = lessonOpen ? [row([...cells, 'lesson'])] : [];
    return {
      columns: `${views.map(() => 'minmax(0, 1fr)').join(' ')} ${SIDEBAR}`,
      rows: `auto ${lessonOpen ? 'auto ' : ''}minmax(0, 1fr) auto`,
      areas: [row([...cells, 'bar']), ...lesson, row([...cells, 'l-ctl']), row([...span, 'l-ctl'])].join(' '),
    };
  }
  const lead = figureOpen ? ['fig'] : [];
  const lines = [
    row([...lead, 'bar', 'bar']),
    ...(lessonOpen ? [row([...lead, 'lesson', 'lesson'])] : []),
    ...views.map((view) => row([...lead, `l-${view}`, `r-${view}`])),
    row([...lead, 'l-cap', 'r-cap']),
    row([...lead, 'l-ctl', 'r-ctl']),
  ];
  return {
    columns: `${figureOpen ? `${FIGURE_COLUMN} ` : ''}minmax(0, 1fr) minmax(0, 1fr)`,
    rows: `auto ${lessonOpen ? 'auto ' : ''}${views.map(() => 'minmax(0, 1fr)').join(' ')} auto auto`,
    areas: lines.join(' '),
  };
}

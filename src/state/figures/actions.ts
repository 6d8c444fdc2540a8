import type { Figure } from './figure';
import type { TeachAction } from '../teach/index';
import { DEFAULT_VIEWS } from '../teach/panelViews';
import type { Action } from '../types';

/** Opening or closing a figure is plain app actions: loadDesign, the lessons' own, and the analysis panel's. */
export type FigureAction = Action;

/** The B-basis interval sent with "off", so that the panel keeps a usable one. */
const DEFAULT_BBASIS = { alpha: 0, beta: 4 } as const;

/**
 * The teaching actions that show part `part` of a figure over the current design: its caption, overlays and
 * iterations, and the analysis panel's settings. Settings a figure does not use are switched off.
 */
export function figureTeachActions(figure: Figure, part: number): TeachAction[] {
  const shown = figure.parts[part];
  if (shown === undefined) throw new RangeError(`part must be an integer in [0, ${figure.parts.length - 1}], got ${part}.`);
  const { operator, bbasis } = shown.analysis;
  const actions: TeachAction[] = [
    { type: 'lessons/showFigure', figure: figure.id, part },
    { type: 'lessons/setSweep', sweep: null },
    { type: 'lessons/setOverlays', overlays: shown.overlays },
    shown.iterations === null
      ? { type: 'lessons/showIterations', shown: false }
      : { type: 'lessons/showIterations', shown: true, last: shown.iterations.last },
  ];
  // A figure of iterations opens on its last level, so that all the iterations its caption names are drawn.
  if (shown.iterations !== null) actions.push({ type: 'lessons/setLevel', level: shown.iterations.last });
  actions.push({ type: 'lessons/showViews', views: shown.views });
  if (operator === undefined) {
    actions.push({ type: 'analysis/setFunctionMode', on: false }, { type: 'analysis/setCompareSchemes', schemes: null });
  } else {
    actions.push(
      { type: 'analysis/setFunctionMode', on: true },
      { type: 'analysis/setPreset', preset: operator.preset },
      { type: 'analysis/setInterval', interval: operator.interval },
      { type: 'analysis/setCompareSchemes', schemes: operator.schemes, styles: operator.styles },
    );
  }
  actions.push(bbasis === undefined ? { type: 'analysis/setBBasis', on: false, ...DEFAULT_BBASIS } : { type: 'analysis/setBBasis', on: true, ...bbasis });
  return actions;
}

/** Closing the figure: its caption and overlays go; the design stays as it is. */
export function closeFigureActions(): FigureAction[] {
  return [
    { type: 'lessons/showFigure', figure: null },
    { type: 'lessons/setOverlays', overlays: [] },
    { type: 'lessons/showIterations', shown: false },
    { type: 'analysis/setCompareSchemes', schemes: null },
    { type: 'lessons/showViews', views: DEFAULT_VIEWS },
  ];
}

import type { ShowView } from '../../state/view/show';

/** Which editor: the first (left) or the second (right, side by side). */
export type PanelSide = 'left' | 'right';

const SELECTORS: Readonly<Record<PanelSide, Readonly<Record<Exclude<ShowView, 'curve'>, string>>>> = {
  left: {
    mask: '.side:not(.second-details) > .mask-chart svg',
    phi: '.side:not(.second-details) > .phi-chart svg',
    sf: '.stage:not(.second-stage) > .panel-sf:not([hidden]) svg, .lesson-analysis .analysis-function .analysis-chart svg',
  },
  right: {
    mask: '.second-details > .mask-chart svg',
    phi: '.second-details > .phi-chart svg',
    sf: '.second-stage > .panel-sf:not([hidden]) svg',
  },
};

/** The chart of this view on this side as drawn now (a panel's own S f first), or null when the page shows none. */
export function panelChart(doc: Document, side: PanelSide, view: Exclude<ShowView, 'curve'>): SVGSVGElement | null {
  const svg = doc.querySelector<SVGSVGElement>(SELECTORS[side][view]);
  if (svg === null) return null;
  const box = svg.getBoundingClientRect();
  return box.width > 0 && box.height > 0 ? svg : null;
}

import type { Selection } from 'd3-selection';
import type { Complex } from '../../core/index';
import { placeRoot, rootsExtent, rootsScales, ROOTS_SIZE } from './rootsScale';
import { complexText, inLeftHalfPlane } from './rootsText';
import { diffAttr, diffText } from '../draw/selectionWrites';
import { t } from '../../i18n/catalog';

export interface RootsPlot {
  /** Draws q's roots; the frame grows to hold them, up to ±4, beyond which a root sits on the frame's edge. */
  update(roots: readonly Complex[]): void;
}

interface Dot {
  readonly z: Complex;
  readonly cx: number;
  readonly cy: number;
  readonly clamped: boolean;
}

/**
 * The complex plane with the unit circle, both axes and the open left half-plane shaded: a symbol whose
 * roots all have negative real parts is Hurwitz, which is what the second paper's total positivity needs.
 */
export function createRootsPlot(parent: Selection<HTMLElement, unknown, null, undefined>): RootsPlot {
  const svg = parent
    .append('svg')
    .attr('class', 'roots-plot')
    .attr('role', 'img')
    .attr('aria-label', t('properties.roots'))
    .attr('viewBox', `0 0 ${ROOTS_SIZE} ${ROOTS_SIZE}`);
  // Fallback presentation attributes; properties.css gives the colours.
  const half = svg.append('rect').attr('class', 'roots-hurwitz').attr('fill', 'none');
  const halfLabel = svg.append('text').attr('class', 'roots-hurwitz-label').text('Re z < 0');
  const real = svg.append('line').attr('class', 'roots-axis roots-real').attr('stroke', 'currentColor');
  const imaginary = svg.append('line').attr('class', 'roots-axis roots-imaginary').attr('stroke', 'currentColor');
  const circle = svg.append('circle').attr('class', 'roots-unit').attr('fill', 'none').attr('stroke', 'currentColor');
  const ticks = svg.append('g').attr('class', 'roots-ticks');
  const dots = svg.append('g').attr('class', 'roots-points');

  let shownExtent: number | null = null;

  return {
    update(roots) {
      const extent = rootsExtent(roots);
      const { x, y } = rootsScales(extent);
      drawDots(roots, extent, x, y);
      // The frame depends on the extent alone, which a sweep of h seldom changes.
      if (extent === shownExtent) return;
      shownExtent = extent;
      const [left, right] = x.range() as [number, number];
      const [bottom, top] = y.range() as [number, number];
      half.attr('x', left).attr('y', top).attr('width', x(0) - left).attr('height', bottom - top);
      halfLabel.attr('x', left + 4).attr('y', top + 14);
      real.attr('x1', left).attr('x2', right).attr('y1', y(0)).attr('y2', y(0));
      imaginary.attr('x1', x(0)).attr('x2', x(0)).attr('y1', top).attr('y2', bottom);
      circle.attr('cx', x(0)).attr('cy', y(0)).attr('r', x(1) - x(0));

      const labels = [
        { text: '1', x: x(1) + 3, y: y(0) + 14 },
        { text: '−1', x: x(-1) - 14, y: y(0) + 14 },
        { text: 'i', x: x(0) + 4, y: y(1) - 3 },
        { text: '−i', x: x(0) + 4, y: y(-1) + 13 },
        { text: 'Re', x: right - 16, y: y(0) - 5 },
        { text: 'Im', x: x(0) + 5, y: top + 12 },
      ];
      ticks
        .selectAll<SVGTextElement, (typeof labels)[number]>('text')
        .data(labels)
        .join('text')
        .attr('x', (d) => d.x)
        .attr('y', (d) => d.y)
        .text((d) => d.text);
    },
  };

  function drawDots(roots: readonly Complex[], extent: number, x: (v: number) => number, y: (v: number) => number): void {
    const data: Dot[] = roots.map((z) => {
      const p = placeRoot(z, extent);
      return { z, cx: x(p.re), cy: y(p.im), clamped: p.clamped };
    });
    dots
      .selectAll<SVGCircleElement, Dot>('circle.root')
      .data(data)
      .join((enter) => enter.append('circle').attr('class', 'root').attr('r', 5).call((c) => c.append('title')))
      .call(diffAttr, 'class', (d) => `root${inLeftHalfPlane(d.z) ? ' hurwitz' : ''}${d.clamped ? ' clamped' : ''}`)
      .call(diffAttr, 'cx', (d) => d.cx)
      .call(diffAttr, 'cy', (d) => d.cy)
      .select<SVGTitleElement>('title')
      .call(diffText, (d) => t('properties.root', { z: complexText(d.z), clamped: d.clamped ? t('properties.clamped') : '' }));
  }
}

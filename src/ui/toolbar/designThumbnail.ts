import { curvePoints, makeMask } from '../../core/index';
import type { Design } from '../../state/types';
import { pointBounds } from '../editor/viewTransform';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** The thumbnail's size in CSS pixels. */
export const THUMBNAIL_SIZE = 48;
/** About this many curve points: a smooth outline at 48 px, computed in well under a millisecond. */
const CURVE_POINTS = 256;

/** The design's limit curve at a coarse level, or null when it cannot be drawn (the polygon is shown alone then). */
function coarseCurve(design: Design): Float64Array | null {
  try {
    const mask = makeMask(design.scheme);
    const points = Float64Array.from(design.points.flat());
    let level = 0;
    while (level < 8 && design.points.length * mask.dilation ** (level + 1) <= CURVE_POINTS) level++;
    if (!design.closed && design.ends === 'interpolate') {
      try {
        return curvePoints(points, mask, level, { closed: false, ends: 'interpolate' });
      } catch {
        // Interpolated ends are not available for this mask; the app draws free ends then, and so does this.
      }
    }
    return curvePoints(points, mask, level, { closed: design.closed });
  } catch {
    return null;
  }
}

/** A small SVG snapshot of a design, its polygon and limit curve framed in a square, for the Saved designs list. */
export function designThumbnail(doc: Document, design: Design, name: string): SVGSVGElement {
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'design-thumbnail');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', `Thumbnail of ${name}`);
  svg.setAttribute('width', String(THUMBNAIL_SIZE));
  svg.setAttribute('height', String(THUMBNAIL_SIZE));
  const curve = coarseCurve(design);
  const box = pointBounds(design.points) ?? { minX: -1, minY: -1, maxX: 1, maxY: 1 };
  // The curve of a free open end, or an overshooting scheme, can leave the polygon's box.
  let { minX, minY, maxX, maxY } = box;
  for (let i = 0; curve !== null && i + 1 < curve.length; i += 2) {
    minX = Math.min(minX, curve[i]!);
    maxX = Math.max(maxX, curve[i]!);
    minY = Math.min(minY, curve[i + 1]!);
    maxY = Math.max(maxY, curve[i + 1]!);
  }
  const span = Math.max(maxX - minX, maxY - minY) || 1;
  const pad = span * 0.08;
  const cx = (minX + maxX) / 2;
  const cy = (minY + maxY) / 2;
  const half = span / 2 + pad;
  // y up, as in the editor: the view box is flipped by drawing −y.
  svg.setAttribute('viewBox', `${cx - half} ${-cy - half} ${2 * half} ${2 * half}`);
  const path = (className: string, values: ArrayLike<number>, closed: boolean): void => {
    const parts: string[] = [];
    for (let i = 0; i + 1 < values.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${values[i]},${-values[i + 1]!}`);
    const node = doc.createElementNS(SVG_NS, 'path');
    node.setAttribute('class', className);
    node.setAttribute('d', parts.join('') + (closed ? 'Z' : ''));
    node.setAttribute('vector-effect', 'non-scaling-stroke');
    svg.append(node);
  };
  path('thumbnail-polygon', design.points.flat(), design.closed);
  if (curve !== null) path('thumbnail-curve', curve, design.closed);
  return svg;
}

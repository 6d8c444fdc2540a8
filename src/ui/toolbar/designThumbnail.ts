import { makeMask } from '../../schemes/index';
import { sampleLevel } from '../../state/level';
import type { Design } from '../../state/types';
import { createJobClient, type JobClient } from '../../worker/jobClient';
import { t } from '../../i18n/catalog';
import { spawnJobWorker } from '../../worker/spawn';

const SVG_NS = 'http://www.w3.org/2000/svg';
/** The thumbnail's size in CSS pixels. */
export const THUMBNAIL_SIZE = 48;
/** At least this many curve points: a smooth outline at 48 px. */
const CURVE_POINTS = 128;

// The curves come from a teaching worker of the list's own, started when the first thumbnail is drawn: the
// subdivision code stays out of the page's first download, and the list never waits for it.
let jobs: JobClient | null = null;

/** The square view box around interleaved points (y flipped, as the editor draws it), with a margin. */
function viewBox(xy: ArrayLike<number>): string {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i + 1 < xy.length; i += 2) {
    minX = Math.min(minX, xy[i]!);
    maxX = Math.max(maxX, xy[i]!);
    minY = Math.min(minY, -xy[i + 1]!);
    maxY = Math.max(maxY, -xy[i + 1]!);
  }
  if (!(minX <= maxX)) return '-1 -1 2 2';
  const half = (Math.max(maxX - minX, maxY - minY) || 1) * 0.58;
  return `${(minX + maxX) / 2 - half} ${(minY + maxY) / 2 - half} ${2 * half} ${2 * half}`;
}

function pathData(xy: ArrayLike<number>, closed: boolean): string {
  const parts: string[] = [];
  for (let i = 0; i + 1 < xy.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${xy[i]},${-xy[i + 1]! + 0}`);
  return parts.join('') + (closed && parts.length > 1 ? 'Z' : '');
}

/**
 * A small SVG snapshot of a saved design for the Saved designs list: its polygon at once, and its limit curve
 * when the teaching worker has computed it (a design it cannot draw keeps the polygon alone).
 */
export function designThumbnail(doc: Document, design: Design, name: string): SVGSVGElement {
  const svg = doc.createElementNS(SVG_NS, 'svg');
  svg.setAttribute('class', 'design-thumbnail');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', t('files.thumbnail', { name }));
  svg.setAttribute('width', String(THUMBNAIL_SIZE));
  svg.setAttribute('height', String(THUMBNAIL_SIZE));
  const points = Float64Array.from(design.points.flat());
  svg.setAttribute('viewBox', viewBox(points));
  const path = (className: string, d: string): SVGPathElement => {
    const node = doc.createElementNS(SVG_NS, 'path');
    node.setAttribute('class', className);
    node.setAttribute('d', d);
    node.setAttribute('vector-effect', 'non-scaling-stroke');
    svg.append(node);
    return node;
  };
  path('thumbnail-polygon', pathData(points, design.closed));
  const curve = path('thumbnail-curve', '');

  let level: number;
  try {
    level = sampleLevel(design, makeMask(design.scheme), CURVE_POINTS);
  } catch {
    return svg;
  }
  jobs ??= createJobClient(spawnJobWorker);
  // A copy goes to the worker: the job's buffers are transferred, and the view box still needs the points.
  const input = { schemes: [design.scheme], points: points.slice(), closed: design.closed, ends: design.ends, level, phiLevel: 0 };
  jobs.run(`thumbnail:${name}`, 'sweep', input, (result) => {
    const drawn = result.ok ? result.output[0]?.curve : undefined;
    if (drawn === undefined || drawn.length === 0) return;
    curve.setAttribute('d', pathData(drawn, design.closed));
    // The curve of a free open end, or of an overshooting scheme, can leave the polygon's box.
    svg.setAttribute('viewBox', viewBox(Float64Array.from([...points, ...drawn])));
  });
  return svg;
}

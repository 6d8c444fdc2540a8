import { IDENTITY, type Affine } from '../../state/points/svgPath';
import { compose, parseTransform } from '../../state/points/svgTransform';
import { pointsFromPath, type ImportedPoints } from '../../state/points/text';

/** Larger files are refused before they are read: a polygon of 5000 points fits in far less. */
export const MAX_SVG_BYTES = 5 * 1024 * 1024;

const SHAPES = 'path, polygon, polyline';

/** The path data a <path>, <polygon> or <polyline> draws. */
function shapeData(shape: Element): string {
  if (shape.localName === 'path') return shape.getAttribute('d') ?? '';
  const numbers = (shape.getAttribute('points') ?? '').trim().split(/[\s,]+/).filter(Boolean);
  const pairs: string[] = [];
  for (let i = 0; i + 1 < numbers.length; i += 2) pairs.push(`${numbers[i]},${numbers[i + 1]}`);
  if (pairs.length === 0) return '';
  return `M${pairs.join(' L')}${shape.localName === 'polygon' ? ' Z' : ''}`;
}

/** The map from a shape's coordinates to the root's: its own transform and every ancestor's. */
function toRoot(shape: Element): { readonly ok: true; readonly affine: Affine } | { readonly ok: false; readonly error: string } {
  let affine = IDENTITY;
  for (let node: Element | null = shape; node !== null; node = node.parentElement) {
    const text = node.getAttribute('transform');
    if (text === null) continue;
    const parsed = parseTransform(text);
    if (!parsed.ok) return parsed;
    affine = compose(parsed.affine, affine);
  }
  return { ok: true, affine };
}

/**
 * The polygon of an SVG file: Ripplet's own control polygon (class "polygon") if the file has one, else the
 * first path, polygon or polyline drawn with straight lines only. The file is parsed as XML and never shown.
 */
export function pointsFromSvgText(text: string, parser: DOMParser = new DOMParser()): ImportedPoints {
  const doc = parser.parseFromString(text, 'image/svg+xml');
  if (doc.querySelector('parsererror') !== null || doc.documentElement.localName !== 'svg') {
    return { ok: false, error: 'The file was not used: it is not a well-formed SVG file. Nothing was changed.' };
  }
  const shapes = [...doc.querySelectorAll(SHAPES)];
  if (shapes.length === 0) return { ok: false, error: 'The file was not used: it has no path, polygon or polyline. Nothing was changed.' };
  const ordered = [...shapes.filter((s) => s.classList.contains('polygon')), ...shapes.filter((s) => !s.classList.contains('polygon'))];
  let firstError: string | null = null;
  for (const shape of ordered) {
    const transform = toRoot(shape);
    const result = transform.ok ? pointsFromPath(shapeData(shape), transform.affine) : { ok: false as const, error: `The file was not used: ${transform.error}. Nothing was changed.` };
    if (result.ok) {
      const which = shapes.length === 1 ? `its ${shape.localName}` : `${shape.localName} ${shapes.indexOf(shape) + 1} of ${shapes.length}`;
      return { ...result, from: `the SVG file (${which}, ${result.closed ? 'closed' : 'open'})` };
    }
    firstError ??= result.error;
  }
  return { ok: false, error: firstError ?? 'The file was not used. Nothing was changed.' };
}

/** Reads a chosen file and gives its polygon, or why not. */
export async function pointsFromSvgFile(file: File): Promise<ImportedPoints> {
  if (file.size > MAX_SVG_BYTES) return { ok: false, error: `The file was not used: ${file.name} is larger than 5 MB. Nothing was changed.` };
  try {
    return pointsFromSvgText(await file.text());
  } catch (error) {
    return { ok: false, error: `The file was not read: ${error instanceof Error ? error.message : String(error)}. Nothing was changed.` };
  }
}

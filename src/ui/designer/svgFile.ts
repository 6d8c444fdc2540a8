import { MAX_SVG_BYTES } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import { readSubpaths, type RawSubpath } from '../../state/points/curvePath';
import type { Frame } from '../../state/points/importedPath';
import { IDENTITY, type Affine } from '../../state/points/svgPath';
import { compose, parseTransform } from '../../state/points/svgTransform';
import { pointsFromSubpaths, type Imported } from '../../state/points/text';
import { fileText } from '../toolbar/fileText';

export { MAX_SVG_BYTES };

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

/** A shape as the messages name it: "its path" when it is the only one, else "path 2 of 3". */
function shapeName(shape: Element, shapes: readonly Element[]): string {
  if (shapes.length === 1) return t('curvesIn.onlyShape', { kind: shape.localName });
  return t('curvesIn.nthShape', { kind: shape.localName, index: String(shapes.indexOf(shape) + 1), count: String(shapes.length) });
}

type ToRoot = { readonly ok: true; readonly affine: Affine } | { readonly ok: false; readonly error: string };

/**
 * The map from each shape's coordinates to the root's (its own transform and every ancestor's), in one walk of
 * the document: composing each element's transform onto its parent's keeps 4,000 nested groups linear.
 */
function shapeTransforms(doc: Document): Map<Element, ToRoot> {
  const maps = new Map<Element, ToRoot>();
  const shapes = new Map<Element, ToRoot>();
  const walker = doc.createTreeWalker(doc.documentElement, NodeFilter.SHOW_ELEMENT);
  for (let node = walker.currentNode as Element | null; node !== null; node = walker.nextNode() as Element | null) {
    const parent: ToRoot = (node.parentElement && maps.get(node.parentElement)) ?? { ok: true, affine: IDENTITY };
    const text = node.getAttribute('transform');
    let own: ToRoot = parent;
    if (parent.ok && text !== null) {
      const parsed = parseTransform(text);
      own = parsed.ok ? { ok: true, affine: compose(parent.affine, parsed.affine) } : parsed;
    }
    maps.set(node, own);
    if (node.matches(SHAPES)) shapes.set(node, own);
  }
  return shapes;
}

/**
 * Why a file with a document type's internal subset or an entity declaration is refused before it is parsed: the
 * parser would expand its entities on the main thread, and a few kilobytes of them freeze or crash the tab.
 */
function declarationError(text: string): string | null {
  const doctype = text.search(/<!DOCTYPE/i);
  const subset = doctype >= 0 && /^[^>[]*\[/.test(text.slice(doctype, doctype + 4096));
  if (!subset && !/<!ENTITY/i.test(text)) return null;
  return t('curvesIn.fileEntities');
}

/** The root's viewBox y range, the frame y is mirrored in, or undefined when it has none that reads. */
function viewBoxFrame(root: Element): Frame | undefined {
  const values = (root.getAttribute('viewBox') ?? '').trim().split(/[\s,]+/).map(Number);
  if (values.length !== 4 || !values.every(Number.isFinite) || !(values[3]! > 0)) return undefined;
  return [values[1]!, values[1]! + values[3]!];
}

const FLIP: Affine = [1, 0, 0, -1, 0, 0];

/**
 * Ripplet's own polygon's map from its page coordinates to the design's (its data-to-design transform, written
 * by Export SVG), flipped once for the frame [0, 0]; null for any other shape. The page is y down and unscaled
 * from the design, so only this gives the design's numbers back.
 */
function ownMap(shape: Element): ToRoot | null {
  const text = shape.classList.contains('polygon') ? shape.getAttribute('data-to-design') : null;
  if (text === null) return null;
  const parsed = parseTransform(text);
  return parsed.ok ? { ok: true, affine: compose(FLIP, parsed.affine) } : parsed;
}

/**
 * What an SVG file gives: Ripplet's own control polygon (class "polygon") in its own coordinates if the file has
 * one (mapped back by its data-to-design), else every path, polygon and polyline, mirrored to y up within the viewBox (a single straight one is a
 * polygon at once; curves or several subpaths are kept to choose from and fit). The file is parsed as XML and never shown.
 */
export function pointsFromSvgText(text: string, parser: DOMParser = new DOMParser()): Imported {
  const declared = declarationError(text);
  if (declared !== null) return { ok: false, error: declared };
  const doc = parser.parseFromString(text, 'image/svg+xml');
  if (doc.querySelector('parsererror') !== null || doc.documentElement.localName !== 'svg') {
    return { ok: false, error: t('curvesIn.fileMalformed') };
  }
  const shapes = [...doc.querySelectorAll(SHAPES)];
  if (shapes.length === 0) return { ok: false, error: t('curvesIn.fileNoShapes') };
  const transforms = shapeTransforms(doc);
  const own = shapes.filter((s) => s.classList.contains('polygon'));
  const chosen = own.length > 0 ? own.slice(0, 1) : shapes;
  const subpaths: RawSubpath[] = [];
  let firstError: string | null = null;
  for (const shape of chosen) {
    const transform = ownMap(shape) ?? transforms.get(shape) ?? { ok: true, affine: IDENTITY };
    const read = transform.ok ? readSubpaths(shapeData(shape), transform.affine) : transform;
    const which = shapeName(shape, shapes);
    if (read.ok) subpaths.push(...read.subpaths.map((sub) => (chosen.length > 1 ? { ...sub, source: which } : sub)));
    else firstError ??= t('curvesIn.fileShapeError', { error: read.error, which });
  }
  if (subpaths.length === 0) return { ok: false, error: firstError ?? t('curvesIn.fileNotUsed') };
  const which = chosen.length === 1 ? shapeName(chosen[0]!, shapes) : t('curvesIn.shapes', { count: chosen.length });
  // Ripplet's own polygon is mapped to (x, −y) of the design, and an older export drew it flipped once
  // (scale(1, -1)): the frame [0, 0] flips it back to the design's own coordinates.
  const frame: Frame | undefined = own.length > 0 ? [0, 0] : viewBoxFrame(doc.documentElement);
  return pointsFromSubpaths(subpaths, frame, t('curvesIn.fileFrom', { which }));
}

/** Reads a chosen file and gives its polygon or its path, or why not. */
export async function pointsFromSvgFile(file: File): Promise<Imported> {
  if (file.size > MAX_SVG_BYTES) return { ok: false, error: t('curvesIn.fileTooLarge', { name: file.name, mb: String(MAX_SVG_BYTES / 1024 / 1024) }) };
  try {
    return pointsFromSvgText(await fileText(file));
  } catch (error) {
    return { ok: false, error: t('curvesIn.fileUnread', { error: error instanceof Error ? error.message : String(error) }) };
  }
}

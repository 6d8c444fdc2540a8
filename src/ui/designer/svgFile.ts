import { IDENTITY, type Affine } from '../../state/points/svgPath';
import { compose, parseTransform } from '../../state/points/svgTransform';
import { pointsFromPath, type ImportedPoints } from '../../state/points/text';
import { t } from '../../i18n/catalog';
import { fileText } from '../toolbar/fileText';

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
  return t('svgFile.entities');
}

/**
 * The polygon of an SVG file: Ripplet's own control polygon (class "polygon") if the file has one, else the
 * first path, polygon or polyline drawn with straight lines only. The file is parsed as XML and never shown.
 */
export function pointsFromSvgText(text: string, parser: DOMParser = new DOMParser()): ImportedPoints {
  const declared = declarationError(text);
  if (declared !== null) return { ok: false, error: declared };
  const doc = parser.parseFromString(text, 'image/svg+xml');
  if (doc.querySelector('parsererror') !== null || doc.documentElement.localName !== 'svg') {
    return { ok: false, error: t('svgFile.malformed') };
  }
  const shapes = [...doc.querySelectorAll(SHAPES)];
  if (shapes.length === 0) return { ok: false, error: t('svgFile.noShape') };
  const ordered = [...shapes.filter((s) => s.classList.contains('polygon')), ...shapes.filter((s) => !s.classList.contains('polygon'))];
  const transforms = shapeTransforms(doc);
  let firstError: string | null = null;
  for (const shape of ordered) {
    const transform = transforms.get(shape) ?? { ok: true, affine: IDENTITY };
    const result = transform.ok ? pointsFromPath(shapeData(shape), transform.affine) : { ok: false as const, error: t('svgFile.notUsed', { reason: transform.error }) };
    if (result.ok) {
      const which = shapes.length === 1 ? t('svgFile.its', { shape: shape.localName }) : t('svgFile.nth', { shape: shape.localName, n: shapes.indexOf(shape) + 1, count: shapes.length });
      return { ...result, from: t('svgFile.from', { which, shape: t(result.closed ? 'files.recovery.closed' : 'files.recovery.open') }) };
    }
    firstError ??= result.error;
  }
  return { ok: false, error: firstError ?? t('svgFile.unused') };
}

/** Reads a chosen file and gives its polygon, or why not. */
export async function pointsFromSvgFile(file: File): Promise<ImportedPoints> {
  if (file.size > MAX_SVG_BYTES) return { ok: false, error: t('svgFile.tooLarge', { name: file.name, mb: 5 }) };
  try {
    return pointsFromSvgText(await fileText(file));
  } catch (error) {
    return { ok: false, error: t('svgFile.notRead', { reason: error instanceof Error ? error.message : String(error) }) };
  }
}

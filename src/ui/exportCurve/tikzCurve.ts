import { t } from '../../i18n/catalog';
import type { CurveConversion } from './conversion';
import { PX_PER_MM, type CurveExportOptions } from './options';
import { numberWriter } from './pageMap';

const LATEX_SPECIALS: Readonly<Record<string, string>> = {
  '\\': '\\textbackslash{}', '{': '\\{', '}': '\\}', $: '\\$', '&': '\\&', '#': '\\#', '^': '\\^{}', _: '\\_', '%': '\\%', '~': '\\~{}',
};

const latexText = (text: string): string => text.replace(/[\\{}$&#^_%~]/g, (c) => LATEX_SPECIALS[c]!);

/**
 * The TikZ code: one \draw of the cubics, `(p0) .. controls (c1) and (c2) .. (p1) …`, in cm with y up as in the
 * design, from the box's corner; closed with `.. cycle`. With the figure, the dashed control polygon, its points
 * and the legend as nodes under the drawing.
 */
export function curveTikz(conversion: CurveConversion, options: Pick<CurveExportOptions, 'include'>): string {
  const { map, source, path } = conversion;
  const cmPerUnit = map.pxPerUnit / PX_PER_MM / 10;
  const write = numberWriter(Math.min(1e-4, (conversion.tolerance * cmPerUnit) / 100));
  const at = (x: number, y: number): string => `(${write((x - map.box.minX) * cmPerUnit)},${write((y - map.box.minY) * cmPerUnit)})`;
  const s = path.segments;
  const count = s.length / 8;
  const lines = [`% ${latexText(source.label)}`, '\\begin{tikzpicture}'];
  if (options.include === 'figure') {
    const polygon = source.points.map(([x, y]) => at(x, y)).join(' -- ');
    lines.push(`  \\draw[gray, dashed] ${polygon}${source.closed ? ' -- cycle' : ''};`);
  }
  const steps: string[] = [];
  for (let k = 0; k < count; k++) {
    const o = 8 * k;
    const end = source.closed && k === count - 1 ? 'cycle' : at(s[o + 6]!, s[o + 7]!);
    steps.push(`    .. controls ${at(s[o + 2]!, s[o + 3]!)} and ${at(s[o + 4]!, s[o + 5]!)} .. ${end}`);
  }
  if (count > 0) lines.push(`  \\draw[line width=1.5pt, line join=round] ${at(s[0]!, s[1]!)}`, ...steps.map((step, k) => (k === count - 1 ? `${step};` : step)));
  if (options.include === 'figure') {
    for (const [x, y] of source.points) lines.push(`  \\draw[gray, fill=white] ${at(x, y)} circle (2pt);`);
    lines.push(
      `  \\node[anchor=north west, font=\\small] at (0,-0.2) {${latexText(source.label)}};`,
      `  \\node[anchor=north west, font=\\small] at (0,-0.7) {${latexText(t('exportCurve.legend.polygonDashed'))}};`,
    );
  }
  lines.push('\\end{tikzpicture}', '');
  return lines.join('\n');
}

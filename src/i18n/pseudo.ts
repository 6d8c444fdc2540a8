const ACCENTED: Readonly<Record<string, string>> = {
  a: 'á', e: 'é', i: 'í', o: 'ó', u: 'ú', c: 'ç', n: 'ñ', y: 'ý', A: 'Á', E: 'É', I: 'Í', O: 'Ó', U: 'Ú', C: 'Ç', N: 'Ñ',
};

/**
 * English as the pseudo-locale shows it: accented and about 40 % longer, in brackets, so that a layout that only
 * fits English, or a string that never went through the catalog, shows at once. {placeholders} are kept.
 */
export function pseudo(text: string): string {
  if (text === '') return text;
  // Inline maths ($…$, a lesson's) is formulas: kept as it is, as {placeholders} are.
  const parts = text.split(/(\{\w+\}|\$[^$\n]+\$)/);
  const body = parts.map((part, index) => (index % 2 === 1 ? part : [...part].map((char) => ACCENTED[char] ?? char).join(''))).join('');
  const letters = text.replace(/\{\w+\}/g, '').length;
  // In words of at most six, as a translation's longer words would be, so that long sentences can still wrap.
  const padding = '~'.repeat(Math.max(1, Math.round(letters * 0.4))).replace(/(~{6})(?=~)/g, '$1 ');
  return `[${body} ${padding}]`;
}

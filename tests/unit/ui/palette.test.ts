import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { contrast } from './contrast';

const sheet = readFileSync(resolve('src/ui/styles/variables.css'), 'utf8');

/** The #rrggbb custom properties declared in the block that follows `opening` in the sheet. */
function paletteAfter(opening: string): Map<string, string> {
  const start = sheet.indexOf(opening);
  if (start < 0) throw new Error(`no block ${opening}`);
  const body = sheet.slice(start, sheet.indexOf('}', start));
  return new Map([...body.matchAll(/(--[a-z0-9-]+):\s*(#[0-9a-f]{6})\s*;/gi)].map((m) => [m[1]!, m[2]!]));
}

const light = paletteAfter(':root {');
const dark = new Map([...light, ...paletteAfter(":root:not([data-theme='light']) {")]);

const GROUNDS = ['--paper', '--panel', '--hover', '--support', '--warning-bg', '--error-bg', '--info-bg', '--good-bg'];
const TEXT_PAIRS = [
  ['--ink', '--paper'], ['--ink', '--panel'], ['--ink-soft', '--paper'], ['--ink-soft', '--panel'], ['--ink', '--hover'],
  ['--accent-ink', '--accent'], ['--warning-ink', '--warning-bg'], ['--error-ink', '--error-bg'],
  ['--info-ink', '--info-bg'], ['--good-ink', '--good-bg'], ['--ink', '--support'],
] as const;
const GRAPHICS = [
  '--curve', '--control', '--selected', '--phi', '--bar-positive', '--bar-negative', '--field-rule', '--overlay',
  ...Array.from({ length: 10 }, (_, k) => `--series-${k}`), '--pin-1', '--pin-2', '--pin-3', '--pin-4', '--lost', '--iteration',
];

describe.each([['light', light], ['dark', dark]] as const)('the %s palette', (_, palette) => {
  const colour = (name: string): string => {
    const value = palette.get(name);
    if (value === undefined) throw new Error(`${name} is not a #rrggbb colour of the palette`);
    return value;
  };

  it.each(GROUNDS)('the focus ring has at least 3 : 1 contrast on %s', (ground) => {
    expect(contrast(colour('--focus'), colour(ground))).toBeGreaterThanOrEqual(3);
  });

  it.each(TEXT_PAIRS)('text in %s on %s has at least 4.5 : 1 contrast', (ink, ground) => {
    expect(contrast(colour(ink), colour(ground))).toBeGreaterThanOrEqual(4.5);
  });

  it.each(GRAPHICS)('%s has at least 3 : 1 contrast on the paper and the panels', (name) => {
    expect(contrast(colour(name), colour('--paper'))).toBeGreaterThanOrEqual(3);
    expect(contrast(colour(name), colour('--panel'))).toBeGreaterThanOrEqual(3);
  });
});

describe('contrast', () => {
  it('is 21 for black on white and 1 for a colour on itself, whichever comes first', () => {
    expect(contrast('#000000', '#ffffff')).toBeCloseTo(21, 10);
    expect(contrast('#ffffff', '#000000')).toBeCloseTo(21, 10);
    expect(contrast('#1d4ed8', '#1d4ed8')).toBe(1);
  });

  it('gives the old amber focus ring #f59e0b the 2.15 : 1 on white that the issue measured', () => {
    expect(contrast('#f59e0b', '#ffffff')).toBeCloseTo(2.15, 2);
  });
});

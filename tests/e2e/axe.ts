import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Frame, Page } from '@playwright/test';

const source = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

export interface Violation {
  readonly id: string;
  readonly impact: string | null;
  readonly help: string;
  readonly targets: string[];
}

/**
 * Runs axe-core on the page (or a frame) and returns its serious and critical violations. The page's CSP forbids
 * inline scripts, so axe is evaluated through the DevTools protocol, which the CSP does not govern.
 */
export async function seriousViolations(target: Page | Frame): Promise<Violation[]> {
  return (await allViolations(target)).filter((v) => v.impact === 'serious' || v.impact === 'critical');
}

/** Every violation axe-core finds, moderate and minor ones too. */
export async function allViolations(target: Page | Frame): Promise<Violation[]> {
  await target.evaluate(source);
  const violations = await target.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<{ violations: { id: string; impact: string | null; help: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const result = await axe.run(document, { resultTypes: ['violations'] });
    return result.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help, targets: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) }));
  });
  return violations;
}

import { afterEach, describe, expect, it, vi } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import type { AppState } from '../../../../src/state/types';
import { createCurveExportDialog } from '../../../../src/ui/exportCurve/dialog';
import { typeInto, unmount } from '../mount';

const PALETTE = { curve: '#1d4ed8', control: '#6b7280', paper: '#ffffff', ink: '#111827', overlay: '#9ca3af', pins: ['#b91c1c'] };

function cubicSpline(): AppState {
  const state = initialState();
  return { ...state, design: { ...state.design, scheme: { family: 'bspline', N: 3, M: 2 } } };
}

function open(state: AppState) {
  // happy-dom has no showModal in every version: open is enough for the test.
  const proto = HTMLDialogElement.prototype as unknown as { showModal?: () => void };
  if (typeof proto.showModal !== 'function') proto.showModal = function (this: HTMLDialogElement) { this.open = true; };
  const dialog = createCurveExportDialog(document.body, { getState: () => state, palette: () => PALETTE });
  dialog.open();
  const q = <T extends Element>(selector: string): T => dialog.element.querySelector<T>(selector)!;
  return { dialog, q };
}

describe('Export curve dialog', () => {
  afterEach(() => {
    vi.useRealTimers();
    unmount();
  });

  it('is titled Export curve, asks for format, tolerance, size and what to include, and says what the path is', async () => {
    const { dialog, q } = open(cubicSpline());
    const heading = document.getElementById(dialog.element.getAttribute('aria-labelledby')!)!;
    expect(heading.textContent).toBe('Export curve');
    const labels = [...dialog.element.querySelectorAll('label')].map((l) => l.textContent);
    expect(labels).toEqual(['Format', 'Tolerance', 'Size (longer side)', 'Include']);
    const formats = [...q<HTMLSelectElement>('select').options].map((o) => o.textContent);
    expect(formats).toEqual(['SVG path', 'DXF', 'TikZ']);
    await vi.waitFor(() => expect(q('.curve-export-line').textContent).toBe('5 Bézier segments, max error 0 px'), { timeout: 10_000 });
    expect(q('.curve-export-kind').textContent).toBe('exact: this curve is a B-spline');
    expect(q<HTMLButtonElement>('.curve-export-download').disabled).toBe(false);
  });

  it('refuses a tolerance that is not a number above 0, and converts again when it is one', async () => {
    const { q } = open(cubicSpline());
    const tolerance = q<HTMLInputElement>('input');
    typeInto(tolerance, '-1');
    expect(tolerance.getAttribute('aria-invalid')).toBe('true');
    expect(q('.curve-export-note').textContent).toBe('Tolerance must be a number above 0.');
    expect(q<HTMLButtonElement>('.curve-export-copy').disabled).toBe(true);
    typeInto(tolerance, '0.5');
    expect(tolerance.getAttribute('aria-invalid')).toBe('false');
    await vi.waitFor(() => expect(q<HTMLButtonElement>('.curve-export-copy').disabled).toBe(false), { timeout: 10_000 });
  });
});

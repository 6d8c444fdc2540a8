// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { buildTable } from '../../../../src/ui/nonvisual/dataTable';

describe('the data table', () => {
  it('is a table with a caption, column headers and row headers', () => {
    const [table] = buildTable(document, { caption: 'Mask coefficients', headers: ['Coefficient', 'Exact value'], count: 2, row: (k) => [`a${k}`, k === 0 ? '1/4' : '3/4'] });
    document.body.replaceChildren(table!);
    expect(document.querySelector('caption')!.textContent).toBe('Mask coefficients');
    expect([...document.querySelectorAll('thead th')].map((th) => [th.textContent, th.getAttribute('scope')])).toEqual([['Coefficient', 'col'], ['Exact value', 'col']]);
    expect([...document.querySelectorAll('tbody tr')].map((tr) => tr.textContent)).toEqual(['a01/4', 'a13/4']);
    expect(document.querySelector('tbody th')!.getAttribute('scope')).toBe('row');
  });

  it('shows at most 200 rows of a long series, and says which', () => {
    const parts = buildTable(document, { caption: 'Samples', headers: ['i'], count: 1000, row: (i) => [String(i)] });
    expect(parts).toHaveLength(2);
    const rows = [...parts[0]!.querySelectorAll('tbody tr')].map((tr) => tr.textContent);
    // A stride of ⌈999 / 199⌉ = 6: 0, 6, …, 996 (167 rows) and the last, 999.
    expect(rows).toHaveLength(168);
    expect(rows.slice(0, 3)).toEqual(['0', '6', '12']);
    expect(rows.slice(-2)).toEqual(['996', '999']);
    expect(parts[1]!.textContent).toBe('One sample in 6 of 1,000 is shown, and the last (168 rows).');
  });

  it('says so when there is nothing to list', () => {
    expect(buildTable(document, null)[0]!.textContent).toBe('Nothing is drawn, so there is nothing to list.');
  });
});

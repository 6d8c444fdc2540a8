import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { parseLink } from '../../../../src/state/link/link';
import { linkOpening } from '../../../../src/state/link/open';

const PTS = 'closed=1&pts=0,0;1,0;1,1;0,1';

/** The sweep the link opens and what it says, opened into a fresh app. */
function openSweep(hash: string): { sweep: unknown; warnings: readonly string[] } {
  const link = parseLink(hash);
  if (!link.ok) throw new Error(link.error);
  const opening = linkOpening(link, initialState(), { loadDesign: true });
  const action = opening.actions.find((a) => a.type === 'lessons/setSweep');
  return { sweep: action && 'sweep' in action ? action.sweep : undefined, warnings: opening.warnings };
}

describe('sweep= in a link', () => {
  it('keeps the values the scheme can draw', () => {
    expect(openSweep(`#family=pitolli&h=0.5&N=2&M=2&${PTS}&sweep=0.75,0.5`)).toEqual({ sweep: [0.75, 0.5], warnings: [] });
  });

  it('drops values out of range or repeated, and names them', () => {
    const opened = openSweep(`#family=pitolli&h=0.5&N=2&M=2&${PTS}&sweep=0.75,0.5,99,0.5`);
    expect(opened.sweep).toEqual([0.75, 0.5]);
    expect(opened.warnings).toEqual(["The link's sweep lists h = 99, 0.5, which this scheme cannot draw (out of range or repeated); the sweep shows h = 0.75, 0.5."]);
  });

  it('leaves the sweep out when nothing can be drawn: huge values, or a B-spline, which has no h', () => {
    const huge = openSweep(`#family=pitolli&h=0.5&N=2&M=2&${PTS}&sweep=1e308,-1e308`);
    expect(huge.sweep).toBeNull();
    expect(huge.warnings[0]).toMatch(/so the sweep was left out/);
    const bspline = openSweep(`#family=bspline&N=3&M=2&${PTS}&sweep=0.75`);
    expect(bspline.sweep).toBeNull();
    expect(bspline.warnings[0]).toMatch(/h = 0\.75.*left out/);
  });

  it('checks the values against the scheme of the link, not the one on screen', () => {
    // The app starts on Pitolli; a GPP link's h values are above GPP's bound, and are kept.
    const opened = openSweep(`#family=gpp&m=3&h=3.5&${PTS}&sweep=3.25,3.5`);
    expect(opened).toEqual({ sweep: [3.25, 3.5], warnings: [] });
  });
});

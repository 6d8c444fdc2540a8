import { figureKey } from '../../state/link/figureKey';
import { FAMILY_KEYS } from '../../state/link/schemeKeys';
import { formatNumber } from '../../state/numberText';
import type { AppState } from '../../state/types';

const attribute = (text: string): string => text.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** element.js beside the app's own page: the deployed site's root, sub-path included. */
export function elementScriptAddress(location: Pick<Location, 'href'>): string {
  return new URL('element.js', location.href).href;
}

/**
 * The <ripplet-editor> attributes of the state's design, as a link names them (parameters in lower case, n for N):
 * scheme, its parameters, points, closed, and ends, level and figure when they are not the defaults.
 */
export function elementAttributes(state: AppState): [name: string, value: string][] {
  const { scheme, points, closed, ends, level } = state.design;
  const pairs: [string, string][] = [['scheme', scheme.family]];
  for (const [key, value] of FAMILY_KEYS[scheme.family].write(scheme)) pairs.push([key.toLowerCase(), value]);
  pairs.push(['points', points.map(([x, y]) => `${formatNumber(x)},${formatNumber(y)}`).join(';')]);
  pairs.push(['closed', closed ? 'true' : 'false']);
  if (!closed && ends !== 'free') pairs.push(['ends', ends]);
  pairs.push(['level', String(level)]);
  const figure = figureKey.current(state);
  if (figure !== undefined) pairs.push(['figure', figure]);
  return pairs;
}

/** The HTML that shows the state's design in any page: element.js as a module, then the element. */
export function elementSnippetFor(location: Pick<Location, 'href'>, state: AppState): string {
  const attributes = elementAttributes(state).map(([name, value]) => ` ${name}="${attribute(value)}"`).join('');
  return `<script type="module" src="${attribute(elementScriptAddress(location))}"></script>\n<ripplet-editor${attributes}></ripplet-editor>`;
}

import { figureKey } from '../figures';
import type { LinkExtras } from '../hash';
import type { AppState } from '../types';

/** The lessons' keys of the share link: the figure shown (with its part) and the h values swept. */
export function linkExtras(state: AppState): LinkExtras {
  const { figure, part, sweep } = state.teach.lessons;
  return { figure: figure === null ? null : figureKey(figure, part), sweep };
}

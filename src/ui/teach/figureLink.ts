import { figureFromKey } from '../../state/figures';
import { figureTeachActions, type FigureAction } from '../../state/figures/actions';
import { parseLink } from '../../state/hash';
import { splitViewOptions } from '../../state/viewOptions';

/** The teaching actions a link asks for (its figure and sweep), or a warning when it names an unknown figure. */
export function linkTeachActions(hash: string): { readonly actions: FigureAction[]; readonly warning: string | null } {
  const link = parseLink(splitViewOptions(hash).rest);
  if (!link.ok) return { actions: [], warning: null };
  const actions: FigureAction[] = [];
  let warning: string | null = null;
  if (link.figure !== null) {
    const found = figureFromKey(link.figure);
    if (found === null) warning = `The link names the figure '${link.figure}', which does not exist; its design was opened without it.`;
    else actions.push(...figureTeachActions(found.figure, found.part));
  }
  if (link.sweep !== null) actions.push({ type: 'lessons/setSweep', sweep: link.sweep });
  return { actions, warning };
}

import { figureFromKey, figureKey } from '../../state/figures';
import { figureTeachActions, type FigureAction } from '../../state/figures/actions';
import { formatHash, parseLink } from '../../state/hash';
import type { AppState } from '../../state/types';

/**
 * The lessons' part of the share link. The app's own link writer rewrites the design keys at most every 250 ms;
 * waiting longer than that after the last change, and adding fig= and sweep= then, keeps both writers' work.
 */
const SETTLE_MS = 400;

/** The teaching actions a link asks for (its figure and sweep), or a warning when it names an unknown figure. */
export function linkTeachActions(hash: string): { readonly actions: FigureAction[]; readonly warning: string | null } {
  const link = parseLink(hash);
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

/** Keeps fig= and sweep= in the URL while a figure or a sweep is shown, and removes them after. */
export function createFigureLink(replace: (hash: string) => void) {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let wanted: AppState | null = null;

  const extrasOf = (state: AppState) => {
    const { figure, part, sweep } = state.teach.lessons;
    return { figure: figure === null ? null : figureKey(figure, part), sweep };
  };

  function write(): void {
    timer = null;
    if (wanted === null) return;
    const hash = formatHash(wanted.design, extrasOf(wanted));
    wanted = null;
    replace(hash);
  }

  return {
    /** Called on every render: schedules a write when the design, figure or sweep changed. */
    update(state: AppState, previous: AppState | null): void {
      const extras = extrasOf(state);
      const before = previous === null ? { figure: null, sweep: null } : extrasOf(previous);
      const lessonsChanged = extras.figure !== before.figure || extras.sweep !== before.sweep;
      const shown = extras.figure !== null || extras.sweep !== null;
      if (!lessonsChanged && !(shown && state.design !== previous?.design)) return;
      wanted = state;
      if (timer !== null) clearTimeout(timer);
      timer = setTimeout(write, SETTLE_MS);
    },
  };
}

import { familyOf } from '../../schemes/index';
import { designsEqual } from '../design';
import { figureById, figureLabel } from '../figures';
import { figureTeachActions } from '../figures/actions';
import { carrySweep } from '../figures/sweep';
import { addNotice } from '../notices';
import { choiceOf } from '../params';
import type { Action, AppState, Design } from '../types';
import { reduceTeach } from './index';
import type { AnalysisState } from './analysis';
import type { LessonsState } from './lessons';
import { DEFAULT_VIEWS } from './panelViews';
import { t } from '../../i18n/catalog';

/** The cause of the one notice that says what became of the overlays. */
export const OVERLAYS_CAUSE = 'overlays-lifecycle';

type Change = { lessons: LessonsState; analysis: AnalysisState; notes: string[] };

/** Closes the figure the way "Close figure" does: its caption, overlays and iterations go. */
function closed(lessons: LessonsState): LessonsState {
  const figure = lessons.figure === null ? null : figureById(lessons.figure);
  const hadIterations = figure?.parts[lessons.part]?.iterations != null;
  const iterations = hadIterations ? { ...lessons.iterations, shown: false, playing: false } : lessons.iterations;
  return { ...lessons, figure: null, part: 0, overlays: [], computed: [], iterations, views: DEFAULT_VIEWS, figureDesign: null };
}

const nameOf = (lessons: LessonsState): string => (lessons.figure === null ? '' : figureLabel(lessons.figure));

/** A design from a file, a saved design or a link: what belonged to the previous design goes. */
function afterLoad(change: Change, design: Design, opening: boolean, source?: string): void {
  const { lessons } = change;
  const removed: string[] = [];
  let next = lessons;
  const part = lessons.figure === null ? undefined : figureById(lessons.figure)?.parts[lessons.part];
  if (part !== undefined && designsEqual(part.design, design)) next = { ...next, figureDesign: design };
  else if (lessons.figure !== null) {
    // Opening another figure replaces this one, which needs no words.
    if (!opening) removed.push(t('change.figureClosed', { figure: nameOf(lessons) }));
    next = closed(next);
  }
  if (next.pins.length > 0) {
    removed.push(t('change.pins', { count: next.pins.length }));
    next = { ...next, pins: [] };
  }
  if (next.sweep !== null) {
    removed.push(t('change.sweepStopped'));
    next = { ...next, sweep: null };
  }
  change.lessons = next;
  const opened = source === undefined ? t('change.newDesign') : t('change.opened', { source });
  if (removed.length > 0) change.notes.push(t('change.removed', { opened, removed: removed.join(', ') }));
  else if (source !== undefined) change.notes.push(opened);
}

/** Undo or Redo onto the design of another part of the open figure shows that part: the figure's parts are one history. */
function otherPart(change: Change, state: AppState): boolean {
  const { lessons } = change;
  const figure = lessons.figure === null ? null : figureById(lessons.figure);
  const part = lessons.figureParts.find((shown) => shown.design === state.design && shown.part !== lessons.part)?.part;
  if (figure === null || part === undefined) return false;
  let teach = { ...state.teach, lessons, analysis: change.analysis };
  for (const step of figureTeachActions(figure, part)) teach = reduceTeach(teach, step);
  change.lessons = { ...teach.lessons, figureDesign: state.design, undoneFigure: null };
  change.analysis = teach.analysis;
  return true;
}

/** Undo past the design a figure was opened with closes the figure; Redo back to that design reopens it. */
function afterHistory(change: Change, state: AppState, action: 'history/undo' | 'history/redo'): void {
  if (otherPart(change, state)) return;
  const { lessons } = change;
  if (action === 'history/undo' && lessons.figure !== null && lessons.figureDesign !== null && state.history.future.includes(lessons.figureDesign)) {
    change.notes.push(t('change.undoneFigure', { figure: nameOf(lessons) }));
    change.lessons = { ...closed(lessons), undoneFigure: { figure: lessons.figure, part: lessons.part, design: lessons.figureDesign } };
    return;
  }
  const undone = lessons.undoneFigure;
  if (action !== 'history/redo' || undone === null || lessons.figure !== null) return;
  if (state.design !== undone.design && !state.history.past.includes(undone.design)) return;
  const figure = figureById(undone.figure);
  if (figure === null) return;
  let teach = { ...state.teach, lessons, analysis: change.analysis };
  for (const step of figureTeachActions(figure, undone.part)) teach = reduceTeach(teach, step);
  change.lessons = { ...teach.lessons, figureDesign: undone.design, undoneFigure: null };
  change.analysis = teach.analysis;
  change.notes.push(t('change.figureAgain', { figure: figureLabel(undone.figure) }));
}

/** A change of family ends a figure of another family, and carries a sweep of h over or replaces it. */
function afterScheme(change: Change, before: AppState, after: AppState): void {
  const from = before.design.scheme;
  const to = after.design.scheme;
  if (from === to) return;
  let { lessons } = change;
  const part = lessons.figure === null ? undefined : figureById(lessons.figure)?.parts[lessons.part];
  if (part !== undefined && choiceOf(part.design.scheme) !== choiceOf(to) && choiceOf(from) !== choiceOf(to)) {
    change.notes.push(t('change.otherFamily', { figure: nameOf(lessons), scheme: familyOf(part.design.scheme).label(part.design.scheme) }));
    lessons = closed(lessons);
  }
  if (lessons.sweep !== null) {
    const carried = carrySweep(from, to, lessons.sweep);
    if (carried.note !== null) change.notes.push(carried.note.charAt(0).toUpperCase() + carried.note.slice(1));
    if (carried.sweep !== lessons.sweep) lessons = { ...lessons, sweep: carried.sweep };
  }
  change.lessons = lessons;
}

/**
 * The state after an action, with the teaching overlays kept true to the design: pins, sweeps and figures belong
 * to the design they were made for. A new design (file, saved design, link) removes them, Undo past a figure's
 * design closes it, a change of family closes a figure of another family and carries a sweep over or replaces it.
 * Whatever changed is said in one notice, which replaces the previous one of its kind.
 */
export function keepOverlaysTrue(before: AppState, after: AppState, action: Action): AppState {
  const change: Change = { lessons: after.teach.lessons, analysis: after.teach.analysis, notes: [] };
  if (after.design !== before.design) {
    if (action.type === 'design/load') afterLoad(change, after.design, false, action.source);
    if (action.type === 'figures/open') afterLoad(change, after.design, true);
    if (action.type === 'history/undo' || action.type === 'history/redo') afterHistory(change, after, action.type);
    afterScheme(change, before, after);
  } else if (action.type === 'design/load' && action.source !== undefined && after.notices === before.notices) {
    change.notes.push(t('change.sameDesign', { source: action.source }));
  }
  let { lessons } = change;
  // A figure opened now belongs to the design it was opened on.
  const opened = lessons.figure !== null && (lessons.figure !== before.teach.lessons.figure || lessons.part !== before.teach.lessons.part);
  if (opened && lessons.figureDesign !== after.design) {
    const kept = lessons.figure === before.teach.lessons.figure ? lessons.figureParts.filter((shown) => shown.part !== lessons.part) : [];
    lessons = { ...lessons, figureDesign: after.design, undoneFigure: null, figureParts: [...kept, { design: after.design, part: lessons.part }] };
  }
  if (lessons.figure === null && (lessons.figureDesign !== null || lessons.figureParts.length > 0)) lessons = { ...lessons, figureDesign: null, figureParts: [] };
  if (lessons === after.teach.lessons && change.analysis === after.teach.analysis && change.notes.length === 0) return after;
  // A figure that drew S f for its own schemes hands Function mode back to the live scheme when it closes.
  const shut = after.teach.lessons.figure !== null && lessons.figure === null;
  const analysis = shut && change.analysis.compare !== null ? { ...change.analysis, compare: null } : change.analysis;
  const notices = change.notes.length === 0 ? after.notices : addNotice(after.notices, 'info', `${change.notes.join('. ')}.`, OVERLAYS_CAUSE);
  return { ...after, teach: { ...after.teach, lessons, analysis }, notices };
}

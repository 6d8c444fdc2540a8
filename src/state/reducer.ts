import { familyOf } from '../schemes/index';
import { pointCountError, validateDesign } from './design';
import { beginGesture, cancelGesture, change, commitGesture, redo, undo, type Timeline } from './history';
import { MAX_LEVEL, MAX_POINTS } from '../core/budgets';
import { openFigure } from './figures/open';
import { newDesign } from './actions/newDesign';
import { isFrameAction, reduceFrame } from './frame';
import { addNotice, dismissNotice, resolveNotices } from './notices';
import { recalledScheme, rememberScheme } from './schemeMemory';
import { indexAfterMove, movePointTo } from './actions/movePointTo';
import { setPoints } from './actions/setPoints';
import { fitPolygon } from './actions/fitPolygon';
import { isDesignerAction, reduceDesigner } from './designer/index';
import { indexError, pointError, roundPoint } from './pointRules';
import { compareCountError, compareSideOutcome, isCompareSide, setCompare, type Outcome } from './compare/outcome';
import { isCompareAction, reduceCompare } from './compare/state';
import { keepRightPanelTrue } from './compare/panelTeach';
import { isTeachAction, reduceTeach } from './teach/index';
import { keepOverlaysTrue } from './teach/lifecycle';
import { paramSpecs, schemeError, schemeForChoice, valueError, withParam, type ParamName } from './params';
import type { Action, AppState, Design, Level, Scheme } from './types';
import { sameShow } from './view/show';
import { controlCause } from './controlCause';
import { isCourseAction, reduceCourse } from './course/course';
import { isUndoStep } from './undoPolicy';
import { t } from '../i18n/catalog';

function withScheme(design: Design, scheme: Scheme, info?: string): Outcome {
  const error = schemeError(scheme) ?? pointCountError(scheme, design.points.length, design.closed);
  if (error !== null) return { error };
  const next = { ...design, scheme };
  return info === undefined ? { design: next } : { design: next, info };
}

/** setParam; a parameter that bounds another (GPP m or l bound h) brings it back into range, and the user is told. */
function setParam(design: Design, name: ParamName, value: number): Outcome {
  const { scheme } = design;
  const spec = paramSpecs(scheme).find((s) => s.name === name);
  const next = withParam(scheme, name, value);
  if (spec === undefined || next === undefined) return { error: t('refuse.edit.noParam', { name }) };
  const error = valueError(spec, value);
  if (error !== null) return { error };
  const adjusted = familyOf(next).adjust?.(next, name) ?? { scheme: next };
  return withScheme(design, adjusted.scheme, adjusted.info);
}

function levelError(level: Level): string | null {
  if (level === 'auto' || (Number.isInteger(level) && level >= 0 && level <= MAX_LEVEL)) return null;
  return t('refuse.edit.level', { max: String(MAX_LEVEL), level: String(level) });
}

function designOutcome(design: Design, action: Action, recent: AppState['recentSchemes']): Outcome | null {
  const { points } = design;
  if (isCompareSide(action)) return compareSideOutcome(design, action, (side, sideAction) => designOutcome(side, sideAction, recent));
  switch (action.type) {
    case 'design/setCompare':
      return setCompare(design, action.scheme);
    case 'design/setScheme':
      return withScheme(design, action.scheme);
    case 'design/chooseScheme': {
      // The entry's last scheme when it still fits the points, else the current one converted.
      const recalled = withScheme(design, recalledScheme(recent, design.scheme, action.choice));
      return 'error' in recalled ? withScheme(design, schemeForChoice(design.scheme, action.choice)) : recalled;
    }
    case 'design/setParam':
      return setParam(design, action.name, action.value);
    case 'design/movePoint': {
      const error = indexError(action.index, points.length, 'point') ?? pointError(action.point);
      if (error !== null) return { error };
      return { design: { ...design, points: points.map((p, i) => (i === action.index ? roundPoint(action.point) : p)) } };
    }
    case 'design/insertPoint': {
      if (points.length >= MAX_POINTS) return { error: t('refuse.edit.maxPoints', { max: String(MAX_POINTS) }) };
      const error = indexError(action.index, points.length + 1, 'insertion index') ?? pointError(action.point);
      if (error !== null) return { error };
      return { design: { ...design, points: [...points.slice(0, action.index), roundPoint(action.point), ...points.slice(action.index)] } };
    }
    case 'design/deletePoint': {
      const error =
        indexError(action.index, points.length, 'point') ??
        pointCountError(design.scheme, points.length - 1, design.closed) ??
        compareCountError(design, points.length - 1, design.closed);
      if (error !== null) return { error };
      return { design: { ...design, points: [...points.slice(0, action.index), ...points.slice(action.index + 1)] } };
    }
    case 'design/setClosed': {
      const error = pointCountError(design.scheme, points.length, action.closed) ?? compareCountError(design, points.length, action.closed);
      return error === null ? { design: { ...design, closed: action.closed } } : { error };
    }
    case 'design/setEnds':
      return { design: { ...design, ends: action.ends } };
    case 'design/setLevel': {
      const error = levelError(action.level);
      return error === null ? { design: { ...design, level: action.level } } : { error };
    }
    case 'design/setPoints':
      return setPoints(design, action);
    case 'design/movePointTo':
      return movePointTo(design, action);
    case 'design/load': {
      const loaded = validateDesign(action.design);
      return loaded.ok ? { design: loaded.design } : { error: t('refuse.edit.notLoaded', { error: loaded.error }) };
    }
    default:
      return null;
  }
}

function validSelection(selected: number | null, count: number): number | null {
  return selected === null || selected < count ? selected : count > 0 ? count - 1 : null;
}

function selectionAfter(state: AppState, action: Action, count: number): number | null {
  const { selected } = state;
  if (action.type === 'design/insertPoint') return action.index;
  if (action.type === 'design/load') return null;
  if (action.type === 'design/movePointTo' && selected !== null) return indexAfterMove(selected, action.from, action.to);
  if (action.type === 'design/deletePoint' && selected !== null) {
    if (selected > action.index) return selected - 1;
    if (selected === action.index) return count > 0 ? Math.min(action.index, count - 1) : null;
  }
  return validSelection(selected, count);
}

function withTimeline(state: AppState, timeline: Timeline): AppState {
  if (timeline.design === state.design && timeline.history === state.history) return state;
  return { ...state, ...timeline, selected: validSelection(state.selected, timeline.design.points.length) };
}

/**
 * The app state after one action; pure: the input is never changed, and a no-op returns it as it is.
 * Afterwards the teaching overlays are kept true to the design (teach/lifecycle.ts) and the scheme left is remembered.
 */
export function reduce(state: AppState, action: Action): AppState {
  // A lesson's step opens its state through this reducer, as the actions of a link.
  if (isCourseAction(action)) return reduceCourse(state, action, reduce);
  const reduced = action.type === 'figures/open' ? openFigure(state, action, reduceAction)
    : action.type === 'design/new' ? newDesign(state, reduceAction)
      : keepOverlaysTrue(state, reduceAction(state, action), action);
  const next = keepRightPanelTrue(reduced);
  const recentSchemes = rememberScheme(next.recentSchemes, state.design.scheme, next.design.scheme);
  return recentSchemes === next.recentSchemes ? next : { ...next, recentSchemes };
}

function reduceAction(state: AppState, action: Action): AppState {
  if (isFrameAction(action)) return reduceFrame(state, action);
  if (isCompareAction(action)) return reduceCompare(state, action);
  if (isTeachAction(action)) {
    const teach = reduceTeach(state.teach, action);
    return teach === state.teach ? state : { ...state, teach };
  }
  if (isDesignerAction(action)) {
    const designer = reduceDesigner(state.designer, action);
    return designer === state.designer ? state : { ...state, designer };
  }
  const timeline: Timeline = { design: state.design, history: state.history };
  switch (action.type) {
    case 'history/gestureBegin':
      return withTimeline(state, beginGesture(timeline));
    case 'history/gestureCommit':
      return withTimeline(state, commitGesture(timeline));
    case 'history/gestureCancel':
      return withTimeline(state, cancelGesture(timeline));
    case 'history/undo':
      return withTimeline(state, undo(timeline));
    case 'history/redo':
      return withTimeline(state, redo(timeline));
    case 'selection/select': {
      const error = action.index === null ? null : indexError(action.index, state.design.points.length, 'point');
      if (error !== null) return { ...state, notices: addNotice(state.notices, 'error', error) };
      return action.index === state.selected ? state : { ...state, selected: action.index };
    }
    case 'view/setShowLevels':
      return action.show === state.showLevels ? state : { ...state, showLevels: action.show };
    case 'view/setShowReadout':
      return action.show === state.showReadout ? state : { ...state, showReadout: action.show };
    case 'notices/notify':
      return { ...state, notices: addNotice(state.notices, action.kind, action.text, action.cause, action.action) };
    case 'notices/resolve': {
      const notices = resolveNotices(state.notices, action.cause);
      return notices === state.notices ? state : { ...state, notices };
    }
    case 'figures/open':
    case 'design/new':
      return state;
    case 'notices/dismiss': {
      const notices = dismissNotice(state.notices, action.id);
      return notices === state.notices ? state : { ...state, notices };
    }
    case 'points/fitPolygon': {
      const fitted = fitPolygon(state.design, state.designer.imported, action);
      if ('error' in fitted) return { ...state, notices: addNotice(state.notices, 'error', fitted.error, 'points/fitPolygon') };
      const notices = resolveNotices(state.notices, 'points/fitPolygon');
      return { ...state, ...change(timeline, fitted.design), selected: null, notices, designer: { ...state.designer, fit: fitted.report } };
    }
    case 'view/set': {
      const view = { ...state.view, ...action.view };
      const same = view.present === state.view.present && view.embed === state.view.embed && view.lang === state.view.lang && sameShow(view.show, state.view.show);
      return same ? state : { ...state, view };
    }
  }
  if (!isUndoStep(action)) return state;
  const outcome = designOutcome(state.design, action, state.recentSchemes);
  if (outcome === null) return state;
  const cause = controlCause(action);
  if ('error' in outcome) return { ...state, notices: addNotice(state.notices, 'error', outcome.error, cause) };
  const next = change(timeline, outcome.design);
  const resolved = resolveNotices(state.notices, cause);
  if (next === timeline && outcome.info === undefined && resolved === state.notices) return state;
  const notices = outcome.info === undefined ? resolved : addNotice(resolved, 'info', outcome.info);
  return { ...state, ...next, selected: selectionAfter(state, action, outcome.design.points.length), notices };
}

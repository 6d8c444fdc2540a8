import { familyOf } from '../../schemes/index';
import type { AppState, Design, Scheme } from '../types';

/*
 * Side by side, the two editors share one design: the polygon, closed, ends and level are the same, only the
 * scheme differs. Each editor is drawn from a design of its own, made here: the first editor's without the
 * compare scheme, the second's with the compare scheme in its place
 * and the second editor's own teaching state (state.compare.teach). Both are kept while what they hold is
 * unchanged, so that a change to one side's scheme asks nothing of the other side's worker.
 */

/** The design without its compare scheme: what the first (left) editor draws. */
export function primaryDesign(design: Design): Design {
  if (design.compare === undefined) return design;
  const { compare: _compare, ...rest } = design;
  return rest;
}

/** The design with the compare scheme as its scheme, or null when side by side is off: what the second editor draws. */
export function compareDesign(design: Design): Design | null {
  if (design.compare === undefined) return null;
  return { scheme: design.compare, points: design.points, closed: design.closed, ends: design.ends, level: design.level };
}

/** Whether two designs draw the same curve, their parts compared by reference: the one drawn can stand for the other. */
export function sameDrawing(a: Design, b: Design): boolean {
  return a.scheme === b.scheme && a.points === b.points && a.closed === b.closed && a.ends === b.ends && a.level === b.level;
}

/** A projection that gives back the design it gave last time while the parts it is made of are the same objects. */
export function keptDesign(project: (design: Design) => Design | null): (design: Design) => Design | null {
  let last: Design | null = null;
  return (design) => {
    const next = project(design);
    if (next === null) return (last = null);
    if (last !== null && sameDrawing(last, next)) return last;
    return (last = next);
  };
}

/**
 * The state the second editor's views draw: the compare design in place of the design, its own frame in place of
 * the first editor's. The same object for the same state, so that views skip a render with nothing new.
 */
export function createCompareSide(): (state: AppState) => AppState | null {
  const design = keptDesign(compareDesign);
  let last: { readonly from: AppState; readonly side: AppState | null } | null = null;
  return (state) => {
    if (last?.from === state) return last.side;
    const sideDesign = design(state.design);
    const side = sideDesign === null ? null : { ...state, design: sideDesign, frame: state.compare.frame, teach: state.compare.teach };
    last = { from: state, side };
    return side;
  };
}

/** The scheme Compare opens beside the current one: its family says (the B-spline of a ripplet, a ripplet for a B-spline). */
export function defaultCompareScheme(scheme: Scheme): Scheme {
  return familyOf(scheme).compareWith(scheme) as Scheme;
}

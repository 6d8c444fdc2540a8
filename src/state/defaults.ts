import { pitolliScheme } from '../schemes/index';
import { initialCompare } from './compare/state';
import { initialDesigner } from './designer/index';
import { initialFrame } from './frame';
import { initialTeach } from './teach/index';
import { DEFAULT_VIEW_STATE } from './viewOptions';
import { initialCourse } from './course/courseState';
import type { AppState, Design, Point } from './types';

/** The paper's closed polygon Π_c: (0,0), (1,0), (1/2, 2/3), (1,1), (0,1). */
export const PI_C: readonly Point[] = Object.freeze([
  Object.freeze([0, 0] as const),
  Object.freeze([1, 0] as const),
  Object.freeze([1 / 2, 2 / 3] as const),
  Object.freeze([1, 1] as const),
  Object.freeze([0, 1] as const),
]);

/** What the app opens with: Pitolli h = 0.5, N = 2, M = 3 on Π_c, closed, free ends, automatic level. */
export const defaultDesign: Design = Object.freeze({
  scheme: Object.freeze(pitolliScheme(0.5, 2, 3)),
  points: PI_C,
  closed: true,
  ends: 'free',
  level: 'auto',
});

/** A fresh app state around a design: no history, nothing selected, no notices. */
export function initialState(design: Design = defaultDesign): AppState {
  return {
    design,
    history: { past: [], future: [], gestureStart: null },
    selected: null,
    showLevels: false,
    showReadout: false,
    notices: [],
    teach: initialTeach,
    recentSchemes: {},
    designer: initialDesigner,
    frame: initialFrame,
    view: DEFAULT_VIEW_STATE,
    compare: initialCompare,
    course: initialCourse,
  };
}

import { initialAnalysis, reduceAnalysis, type AnalysisAction, type AnalysisState } from './analysis';
import { initialLessons, reduceLessons, type LessonsAction, type LessonsState } from './lessons';
import { initialShape, reduceShape, type ShapeAction, type ShapeState } from './shape';

/** What the teaching panels show. It is view state: not in the history, the link or the autosave. */
export interface TeachState {
  readonly lessons: LessonsState;
  readonly analysis: AnalysisState;
  readonly shape: ShapeState;
}

export type TeachAction = LessonsAction | AnalysisAction | ShapeAction;

export const initialTeach: TeachState = { lessons: initialLessons, analysis: initialAnalysis, shape: initialShape };

/** Whether an action belongs to a teaching slice: their types are prefixed with the slice's name. */
export function isTeachAction(action: { readonly type: string }): action is TeachAction {
  return /^(lessons|analysis|shape)\//.test(action.type);
}

/** The teaching state after one of its actions; each slice sees only its own. */
export function reduceTeach(state: TeachState, action: TeachAction): TeachState {
  const [slice] = action.type.split('/');
  if (slice === 'lessons') {
    // An unknown action type of a slice (from an old link or a newer build) leaves the slice as it was.
    const lessons = reduceLessons(state.lessons, action as LessonsAction) ?? state.lessons;
    return lessons === state.lessons ? state : { ...state, lessons };
  }
  if (slice === 'analysis') {
    const analysis = reduceAnalysis(state.analysis, action as AnalysisAction) ?? state.analysis;
    return analysis === state.analysis ? state : { ...state, analysis };
  }
  const shape = reduceShape(state.shape, action as ShapeAction) ?? state.shape;
  return shape === state.shape ? state : { ...state, shape };
}

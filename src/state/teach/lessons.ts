/** Figures, iterations, comparison and cascade: what the teacher is showing (not part of the design). */
export interface LessonsState {
  /** The figure of a paper now shown, by id; its caption is displayed. */
  readonly figure: string | null;
}

export type LessonsAction = { readonly type: 'lessons/showFigure'; readonly figure: string | null };

export const initialLessons: LessonsState = { figure: null };

/** The lessons slice after one action. */
export function reduceLessons(state: LessonsState, action: LessonsAction): LessonsState {
  switch (action.type) {
    case 'lessons/showFigure':
      return action.figure === state.figure ? state : { ...state, figure: action.figure };
  }
}

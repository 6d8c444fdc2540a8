/** Function mode (the operator S f) and the B-basis panel. */
export interface AnalysisState {
  readonly functionMode: boolean;
}

export type AnalysisAction = { readonly type: 'analysis/setFunctionMode'; readonly on: boolean };

export const initialAnalysis: AnalysisState = { functionMode: false };

/** The analysis slice after one action. */
export function reduceAnalysis(state: AnalysisState, action: AnalysisAction): AnalysisState {
  switch (action.type) {
    case 'analysis/setFunctionMode':
      return action.on === state.functionMode ? state : { ...state, functionMode: action.on };
  }
}

/** Shape checks: the line tool, the convexity badge and the curvature comb. */
export interface ShapeState {
  readonly comb: boolean;
}

export type ShapeAction = { readonly type: 'shape/setComb'; readonly on: boolean };

export const initialShape: ShapeState = { comb: false };

/** The shape-checks slice after one action. */
export function reduceShape(state: ShapeState, action: ShapeAction): ShapeState {
  switch (action.type) {
    case 'shape/setComb':
      return action.on === state.comb ? state : { ...state, comb: action.on };
  }
}

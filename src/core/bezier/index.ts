export { curveToBezier } from './curveToBezier';
export type { BezierOptions, BezierPath } from './curveToBezier';
export { curveToBSpline } from './bsplineForm';
export type { BSplineForm, BSplineOptions } from './bsplineForm';

export type { Line, CrossingCounts } from './crossings';
export { signedDistances, lineCrossings, crossingCounts } from './crossings';
export { strictSignChanges } from './signChanges';
export type { Turning } from './convexity';
export { turning, turnsAgainst } from './convexity';
export { curvature } from './curvature';
export type { CombOptions } from './comb';
export { combTeeth, combScale } from './comb';
export { SHAPE_TOLERANCE, extent } from './planar';

// The eigen solvers live on core's floor (internal/eigen.ts), which end elimination needs too; this is their public face.
export { realEigenpairs, realSchur } from './internal/eigen';
export type { EigenPair, RealSchur } from './internal/eigen';

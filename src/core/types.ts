// Core's shared types, read from the floor's leaf (internal/types.ts), which core/internal/ may import too.
export type * from './internal/types';

import type { ParamName, ParamSpec } from './types';

/** A whole-number parameter from min to max, step 1. */
export const whole = (name: ParamName, min: number, max: number, note?: string): ParamSpec =>
  note === undefined ? { name, min, max, step: 1, integer: true } : { name, min, max, step: 1, integer: true, note };

/** A real parameter with a slider step. */
export const real = (name: ParamName, min: number, max: number, step: number, note?: string): ParamSpec =>
  note === undefined ? { name, min, max, step, integer: false } : { name, min, max, step, integer: false, note };

import type { Mask } from '../core/index';
import type { MathNode } from './mathTree';
import type { TotalPositivity } from '../core/index';
import type { MessageKey } from '../i18n/catalog';

/** A scheme as the user chose it: its family's id and that family's parameters. */
export interface SchemeBase {
  readonly family: string;
}

export type ParamName = string;

/** One slider and number box: its range, its step, and a note on what the papers prove. */
export interface ParamSpec {
  readonly name: ParamName;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly integer: boolean;
  /** A strict lower bound (GPP h): values must exceed it; `min` is then the first slider step above it. */
  readonly above?: number;
  /** In the page's language: the family says it through the catalog when it gives its specs. */
  readonly note?: string;
}

/**
 * A key of the scheme object besides `family`, in the order the link writes it: a number (a parameter), or a
 * list of numbers (a custom mask's coefficients, written as exact fractions where they are).
 */
export interface Field {
  readonly name: string;
  readonly kind: 'number' | 'numbers';
  readonly optional?: boolean;
  /** What the key is, for the message when a link lacks it ("the dilation of the custom mask"): a catalog key. */
  readonly hint?: MessageKey;
}

/** Whether a paper proves φ totally positive for these parameters, and the theorem (or why none applies). */
export type Verdict = TotalPositivity;

/** A family's mask formula: the paper's equation with symbols, and the same with the current values put in. */
export interface MaskFormula {
  /** The equation's name and number in its paper, as "Pitolli (25)". */
  readonly name: string;
  /** The formula with symbols, one math line each (long ones are broken before a +). */
  readonly general: readonly MathNode[];
  /** The formula with the scheme's values substituted. */
  readonly instance: readonly MathNode[];
}

/** What a sweep varies: one parameter over a few values, drawn as overlays. */
export interface SweepRule<S> {
  readonly param: ParamName;
  /** The values a new sweep uses. */
  defaults(scheme: S): readonly number[];
  /** Whether this value makes the scheme its B-spline (drawn thin, as the papers do). */
  isBSpline(scheme: S, value: number): boolean;
}

/** What a scheme of one family tells another family starting from it: its degree and dilation, where it has them. */
export interface Traits {
  readonly degree?: number;
  readonly dilation: number;
}

/** One entry of the Scheme selector. */
export interface Choice<S> {
  readonly id: string;
  label(): string;
  /** Whether the scheme is this entry's (a family with two entries tells them apart). */
  owns(scheme: S): boolean;
  /** The scheme the entry starts from when nothing carries over. */
  readonly fallback: S;
  /** The entry's scheme starting from another scheme (its traits, or its mask), before range checks. */
  start(from: Traits, current: SchemeBase, mask: () => Mask): S;
}

/** A parameter changed: the scheme brought back into the range that other parameters imply, and what to tell the user. */
export type Adjusted<S> = { readonly scheme: S; readonly info?: string };

/** Everything one scheme family knows about itself; generic code asks this and never a family's name. */
export interface Family<S extends SchemeBase = SchemeBase> {
  readonly id: S['family'];
  readonly fields: readonly Field[];
  readonly choices: readonly Choice<S>[];
  /** The parameters in display order, with the ranges the UI offers and validation enforces. */
  params(scheme: S): ParamSpec[];
  /** The mask (throws RangeError naming the parameter for a value the mask cannot take). */
  mask(scheme: S): Mask;
  /** The family's name as the papers call it. */
  label(scheme: S): string;
  formula(scheme: S): MaskFormula;
  /** Whether a paper proves φ totally positive (null: no family theorem, the core's symbol test decides). */
  verdict(scheme: S): Verdict | null;
  readonly sweep: SweepRule<S> | null;
  traits(scheme: S): Traits;
  /**
   * The same mask under another family's name (GPP (m, h) and Pitolli M = 2; a B-spline is Pitolli h = 1), with
   * the text Properties shows for it, if any. Switching family and carrying a sweep over go through these.
   */
  twins(scheme: S): readonly { readonly scheme: SchemeBase; readonly text?: string }[];
  /** The scheme Compare opens beside this one. */
  compareWith(scheme: S): SchemeBase;
  /** After a parameter changed: other parameters brought back into range. */
  adjust?(scheme: S, changed: ParamName): Adjusted<S>;
}

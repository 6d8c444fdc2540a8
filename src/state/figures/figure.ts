import { PI_C } from '../defaults';
import type { LineStyle, OverlaySpec } from '../teach/lessons';
import type { PanelView } from '../teach/panelViews';
import type { Design, Scheme } from '../types';

/** What a figure asks of the analysis panel: S f of an expression on an interval, or the B-basis on [α, β]. */
export interface AnalysisSetup {
  readonly operator?: {
    readonly preset: 'paper10';
    readonly interval: readonly [number, number];
    /** The schemes whose S f are drawn, each in its line style; null: the live scheme alone. */
    readonly schemes: readonly Scheme[];
    readonly styles: readonly LineStyle[];
  };
  readonly bbasis?: { readonly alpha: number; readonly beta: number };
}

/** One panel of a figure (left, right, …): the design it shows and what is drawn around it. */
export interface FigurePart {
  readonly name: string;
  readonly design: Design;
  readonly overlays: readonly OverlaySpec[];
  /** Step the subdivision levels 0 … last, or null for no iterations. */
  readonly iterations: { readonly last: number } | null;
  readonly analysis: AnalysisSetup;
  /** What the panel is about, drawn first and in this order: the curve, S f, the mask and φ, the B-basis. */
  readonly views: readonly PanelView[];
}

/** A figure of one of the two papers, as data: opening it recreates it. */
export interface Figure {
  /** Stable id used in share links, e.g. `pitolli-4`. */
  readonly id: string;
  readonly paper: 'Pitolli' | 'Gori–Pezza–Pitolli';
  readonly number: number;
  readonly title: string;
  /** The paper's caption, nearly word for word. */
  readonly caption: string;
  readonly parts: readonly FigurePart[];
}

/** A closed design on the paper's polygon Π_c. */
export function onPiC(scheme: Scheme): Design {
  return { scheme, points: PI_C, closed: true, ends: 'free', level: 'auto' };
}

/** An overlay spec; a thin line is the papers' B-spline reference. */
export function series(scheme: Scheme, style: LineStyle, label: string, weight: OverlaySpec['weight'] = 'normal'): OverlaySpec {
  return { scheme, style, weight, label };
}

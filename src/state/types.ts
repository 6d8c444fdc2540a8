import type { MaskSource } from '../core/index';
import type { SchemeMemory } from './schemeMemory';
import type { MovePointToAction } from './actions/movePointTo';
import type { SetPointsAction } from './actions/setPoints';
import type { NewDesignAction } from './actions/newDesign';
import type { DesignerAction, DesignerState } from './designer/index';
import type { CompareAction, CompareState } from './compare/state';
import type { FrameAction, FrameState } from './frame';
import type { TeachAction, TeachState } from './teach/index';
import type { ViewState } from './viewOptions';

/** A scheme as the user chose it; the same shape the core's makeMask takes. */
export type Scheme = MaskSource;
export type Family = Scheme['family'];

/** What the Scheme selector offers: GPP splits into its k = 2 and k = 4 families; 'custom' is any mask. */
export type SchemeChoice = 'bspline' | 'pitolli' | 'gpp' | 'gpp-l' | 'custom';

export type Point = readonly [number, number];
export type Ends = 'free' | 'interpolate';
export type Level = number | 'auto';

/** The user's work: everything a share link, an autosave or a JSON file holds. */
export interface Design {
  readonly scheme: Scheme;
  readonly points: readonly Point[];
  readonly closed: boolean;
  readonly ends: Ends;
  readonly level: Level;
  /** Side by side (compare= in the link): a second scheme drawn on the same polygon; absent, one editor. */
  readonly compare?: Scheme;
}

/** Which editor a scheme action is for: the first (left) one unless it says 'compare' (the right one). */
export type Side = 'primary' | 'compare';

/** A message for the user; `cause` names what raised it, so that one cause keeps one notice and clears it when it is gone. */
/** What a notice's own button does, beside Dismiss: a name the view maps to a control, never a callback in state. */
export type NoticeAction = 'reload';
export type Notice = {
  readonly kind: 'info' | 'warning' | 'error';
  readonly text: string;
  readonly id: number;
  readonly cause?: string;
  readonly action?: NoticeAction;
};

export interface History {
  readonly past: readonly Design[];
  readonly future: readonly Design[];
  /** The design when the current gesture (drag, slider drag) began; null between gestures. */
  readonly gestureStart: Design | null;
}

export interface AppState {
  readonly design: Design;
  readonly history: History;
  /** Index of the selected control point. */
  readonly selected: number | null;
  readonly showLevels: boolean;
  readonly showReadout: boolean;
  readonly notices: readonly Notice[];
  readonly teach: TeachState;
  /** Each Scheme selector entry's last scheme: switching back restores its parameters. */
  readonly recentSchemes: SchemeMemory;
  readonly designer: DesignerState;
  /** The newest computed frame and what it says; written only by the frame actions. */
  readonly frame: FrameState;
  /** How the page is shown (presentation, embed): the link's view keys, never part of the design. */
  readonly view: ViewState;
  /** What the second editor shows when the design has a compare scheme: its newest frame. */
  readonly compare: CompareState;
}

export type Action =
  | { readonly type: 'setScheme'; readonly scheme: Scheme; readonly side?: Side }
  | { readonly type: 'chooseScheme'; readonly choice: SchemeChoice; readonly side?: Side }
  | { readonly type: 'setParam'; readonly name: 'h' | 'N' | 'M' | 'm' | 'l'; readonly value: number; readonly side?: Side }
  /** Turns side by side on with the given second scheme, or off (null); one undo step, like any design change. */
  | { readonly type: 'setCompare'; readonly scheme: Scheme | null }
  | { readonly type: 'movePoint'; readonly index: number; readonly point: Point }
  | { readonly type: 'insertPoint'; readonly index: number; readonly point: Point }
  | { readonly type: 'deletePoint'; readonly index: number }
  | { readonly type: 'setClosed'; readonly closed: boolean }
  | { readonly type: 'setEnds'; readonly ends: Ends }
  | { readonly type: 'setLevel'; readonly level: Level }
  /** `source` names where the design came from ("'file.json'"): the one notice then says it was opened. */
  | { readonly type: 'loadDesign'; readonly design: Design; readonly source?: string }
  /** Opens a figure of the papers: its design as one undoable step, then its caption, overlays and panels. */
  | { readonly type: 'openFigure'; readonly figure: string; readonly part?: number }
  | { readonly type: 'select'; readonly index: number | null }
  | { readonly type: 'setShowLevels'; readonly show: boolean }
  | { readonly type: 'setShowReadout'; readonly show: boolean }
  | { readonly type: 'gestureBegin' }
  | { readonly type: 'gestureCommit' }
  | { readonly type: 'gestureCancel' }
  | { readonly type: 'undo' }
  | { readonly type: 'redo' }
  | { readonly type: 'notify'; readonly kind: Notice['kind']; readonly text: string; readonly cause?: string; readonly action?: NoticeAction }
  /** The cause of a notice is gone (the overlays were computed after all): its notice goes too. */
  | { readonly type: 'resolve'; readonly cause: string }
  | { readonly type: 'dismiss'; readonly id: number }
  | SetPointsAction
  | NewDesignAction
  | MovePointToAction
  | { readonly type: 'setView'; readonly view: Partial<ViewState> }
  | TeachAction
  | DesignerAction
  | FrameAction
  | CompareAction;

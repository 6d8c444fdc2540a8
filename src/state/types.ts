import type { FamilyId, Scheme } from '../schemes/index';
import type { SchemeMemory } from './schemeMemory';
import type { MovePointToAction } from './actions/movePointTo';
import type { SetPointsAction } from './actions/setPoints';
import type { FitPolygonAction } from './actions/fitPolygon';
import type { NewDesignAction } from './actions/newDesign';
import type { DesignerAction, DesignerState } from './designer/index';
import type { CompareAction, CompareState } from './compare/state';
import type { FrameAction, FrameState } from './frame';
import type { TeachAction, TeachState } from './teach/index';
import type { ViewState } from './viewOptions';
import type { CourseAction } from './course/course';
import type { CourseState } from './course/courseState';

/** A scheme as the user chose it: a family's id and its parameters (src/schemes). */
export type { Scheme };
export type Family = FamilyId;

/** An entry of the Scheme selector (a family may offer two: GPP's k = 2 and k = 4); src/schemes lists them. */
export type SchemeChoice = string;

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
  /** The lesson playing or being written (state/course/): view state, like teach. */
  readonly course: CourseState;
}

export type Action =
  | { readonly type: 'design/setScheme'; readonly scheme: Scheme; readonly side?: Side }
  | { readonly type: 'design/chooseScheme'; readonly choice: SchemeChoice; readonly side?: Side }
  | { readonly type: 'design/setParam'; readonly name: string; readonly value: number; readonly side?: Side }
  /** Turns side by side on with the given second scheme, or off (null); one undo step, like any design change. */
  | { readonly type: 'design/setCompare'; readonly scheme: Scheme | null }
  | { readonly type: 'design/movePoint'; readonly index: number; readonly point: Point }
  | { readonly type: 'design/insertPoint'; readonly index: number; readonly point: Point }
  | { readonly type: 'design/deletePoint'; readonly index: number }
  | { readonly type: 'design/setClosed'; readonly closed: boolean }
  | { readonly type: 'design/setEnds'; readonly ends: Ends }
  | { readonly type: 'design/setLevel'; readonly level: Level }
  /** `source` names where the design came from ("'file.json'"): the one notice then says it was opened. */
  | { readonly type: 'design/load'; readonly design: Design; readonly source?: string }
  /** Opens a figure of the papers: its design as one undoable step, then its caption, overlays and panels. */
  | { readonly type: 'figures/open'; readonly figure: string; readonly part?: number }
  | { readonly type: 'selection/select'; readonly index: number | null }
  | { readonly type: 'view/setShowLevels'; readonly show: boolean }
  | { readonly type: 'view/setShowReadout'; readonly show: boolean }
  | { readonly type: 'history/gestureBegin' }
  | { readonly type: 'history/gestureCommit' }
  | { readonly type: 'history/gestureCancel' }
  | { readonly type: 'history/undo' }
  | { readonly type: 'history/redo' }
  | { readonly type: 'notices/notify'; readonly kind: Notice['kind']; readonly text: string; readonly cause?: string; readonly action?: NoticeAction }
  /** The cause of a notice is gone (the overlays were computed after all): its notice goes too. */
  | { readonly type: 'notices/resolve'; readonly cause: string }
  | { readonly type: 'notices/dismiss'; readonly id: number }
  | SetPointsAction
  | FitPolygonAction
  | NewDesignAction
  | MovePointToAction
  | { readonly type: 'view/set'; readonly view: Partial<ViewState> }
  | TeachAction
  | DesignerAction
  | FrameAction
  | CompareAction
  | CourseAction;

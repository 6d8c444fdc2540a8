import type { MessageKey } from '../../i18n/catalog';

/** One line of the Keyboard shortcuts dialog: the keys (each shown as a key cap) and what they do. */
export interface Shortcut {
  readonly keys: readonly (readonly string[])[];
  readonly action: MessageKey;
}

export interface ShortcutGroup {
  readonly title: MessageKey;
  readonly shortcuts: readonly Shortcut[];
}

/** Escape in the coordinate boxes and in the points table alike. */
const PUT_BACK_COORDINATES: Shortcut = { keys: [['Esc']], action: 'shortcuts.do.putBackItsCoordinates' };

/** Every keyboard shortcut and pointer gesture of the app, in one place; the dialog and the README list these. */
/** Key caps that are words, not keys: the dialog shows them in the page's language. */
export const KEY_WORDS: Readonly<Record<string, MessageKey>> = {
  Drag: 'shortcuts.key.drag',
  'Double-click': 'shortcuts.key.doubleClick',
  Wheel: 'shortcuts.key.wheel',
  Pinch: 'shortcuts.key.pinch',
  Hover: 'shortcuts.key.hover',
  arrow: 'shortcuts.key.arrow',
};

export const SHORTCUTS: readonly ShortcutGroup[] = [
  {
    title: 'shortcuts.group.anywhere',
    shortcuts: [
      { keys: [['Ctrl', 'Z'], ['⌘', 'Z']], action: 'shortcuts.do.undo' },
      { keys: [['Shift', 'Ctrl', 'Z'], ['Ctrl', 'Y'], ['Shift', '⌘', 'Z']], action: 'shortcuts.do.redo' },
      { keys: [['?']], action: 'shortcuts.do.showTheseShortcuts' },
      { keys: [['Esc']], action: 'shortcuts.do.closeADialogOr' },
    ],
  },
  {
    title: 'shortcuts.group.controlPoints',
    shortcuts: [
      { keys: [['Tab'], ['Shift', 'Tab']], action: 'shortcuts.do.focusTheNextOr' },
      { keys: [['←'], ['→'], ['↑'], ['↓']], action: 'shortcuts.do.moveTheFocusedPoint' },
      { keys: [['Shift', 'arrow']], action: 'shortcuts.do.moveItBy0' },
      { keys: [['Insert'], ['I']], action: 'shortcuts.do.insertAPointAfter' },
      { keys: [['Delete'], ['Backspace']], action: 'shortcuts.do.removeTheFocusedPoint' },
      { keys: [['Esc']], action: 'shortcuts.do.duringADragPut' },
      { keys: [['Alt']], action: 'shortcuts.do.duringADragDo' },
    ],
  },
  {
    title: 'shortcuts.group.slidersHNM',
    shortcuts: [
      { keys: [['←'], ['→'], ['↑'], ['↓']], action: 'shortcuts.do.changeTheValueBy' },
      { keys: [['Home'], ['End'], ['PgUp'], ['PgDn']], action: 'shortcuts.do.jumpToAnEnd' },
      { keys: [['Esc']], action: 'shortcuts.do.whileChangingItPut' },
      { keys: [['Enter']], action: 'shortcuts.do.inTheValueBox' },
    ],
  },
  {
    title: 'shortcuts.group.coordinateBoxesXAnd',
    shortcuts: [
      { keys: [['Enter']], action: 'shortcuts.do.setTheSelectedPoint' },
      PUT_BACK_COORDINATES,
    ],
  },
  {
    title: 'shortcuts.group.pointsTable',
    shortcuts: [
      { keys: [['Ctrl', 'V'], ['⌘', 'V']], action: 'shortcuts.do.pastePointsXY' },
      { keys: [['Enter']], action: 'shortcuts.do.setTheEditedPoint' },
      PUT_BACK_COORDINATES,
    ],
  },
  {
    title: 'shortcuts.group.pointer',
    shortcuts: [
      { keys: [['Drag']], action: 'shortcuts.do.moveAControlPoint' },
      { keys: [['Double-click']], action: 'shortcuts.do.insertAPointOn' },
      { keys: [['Wheel'], ['Pinch']], action: 'shortcuts.do.zoom' },
      { keys: [['Hover']], action: 'shortcuts.do.nearTheCurveRead' },
      { keys: [['Esc']], action: 'shortcuts.do.whileDrawingWithThe' },
    ],
  },
];

/** One line of the Keyboard shortcuts dialog: the keys (each shown as a key cap) and what they do. */
export interface Shortcut {
  readonly keys: readonly (readonly string[])[];
  readonly action: string;
}

export interface ShortcutGroup {
  readonly title: string;
  readonly shortcuts: readonly Shortcut[];
}

/** Escape in the coordinate boxes and in the points table alike. */
const PUT_BACK_COORDINATES: Shortcut = { keys: [['Esc']], action: 'Put back its coordinates' };

/** Every keyboard shortcut and pointer gesture of the app, in one place; the dialog and the README list these. */
export const SHORTCUTS: readonly ShortcutGroup[] = [
  {
    title: 'Anywhere',
    shortcuts: [
      { keys: [['Ctrl', 'Z'], ['⌘', 'Z']], action: 'Undo' },
      { keys: [['Shift', 'Ctrl', 'Z'], ['Ctrl', 'Y'], ['Shift', '⌘', 'Z']], action: 'Redo' },
      { keys: [['?']], action: 'Show these shortcuts' },
      { keys: [['Esc']], action: 'Close a dialog, or leave presentation mode' },
    ],
  },
  {
    title: 'Control points',
    shortcuts: [
      { keys: [['Tab'], ['Shift', 'Tab']], action: 'Focus the next or previous point' },
      { keys: [['←'], ['→'], ['↑'], ['↓']], action: 'Move the focused point by 0.01' },
      { keys: [['Shift', 'arrow']], action: 'Move it by 0.1' },
      { keys: [['Insert'], ['I']], action: 'Insert a point after the focused one' },
      { keys: [['Delete'], ['Backspace']], action: 'Remove the focused point' },
      { keys: [['Esc']], action: 'During a drag: put the point back' },
      { keys: [['Alt']], action: 'During a drag: do not snap to the grid' },
    ],
  },
  {
    title: 'Sliders h, N, M …',
    shortcuts: [
      { keys: [['←'], ['→'], ['↑'], ['↓']], action: 'Change the value by one step' },
      { keys: [['Home'], ['End'], ['PgUp'], ['PgDn']], action: 'Jump to an end, or by larger steps' },
      { keys: [['Esc']], action: 'While changing it: put the value back' },
      { keys: [['Enter']], action: 'In the value box: set the typed value' },
    ],
  },
  {
    title: 'Coordinate boxes x and y',
    shortcuts: [
      { keys: [['Enter']], action: 'Set the selected point to the typed coordinates (one undo step)' },
      PUT_BACK_COORDINATES,
    ],
  },
  {
    title: 'Points table',
    shortcuts: [
      { keys: [['Ctrl', 'V'], ['⌘', 'V']], action: 'Paste points: x,y or tab-separated lines, or an SVG path' },
      { keys: [['Enter']], action: 'Set the edited point' },
      PUT_BACK_COORDINATES,
    ],
  },
  {
    title: 'Pointer',
    shortcuts: [
      { keys: [['Drag']], action: 'Move a control point; drag empty space to pan' },
      { keys: [['Double-click']], action: 'Insert a point on the nearest edge' },
      { keys: [['Wheel'], ['Pinch']], action: 'Zoom' },
      { keys: [['Hover']], action: 'Near the curve: read t, γ(t) and κ(t)' },
      { keys: [['Esc']], action: 'While drawing with the Line tool: cancel the line' },
    ],
  },
];

/** The editor strings. */
export default {
  'editor.name': 'Curve editor',
  'editor.curve': 'Limit curve',
  'editor.handle': 'Control point {n} at {point}',
  'editor.panZoom': 'Pan and zoom',
  'editor.moved': 'Point {n} moved to {point}',
  'editor.changed': '{count} points changed',
  'editor.inserted': 'Point {n} inserted at {point}',
  'editor.removed': 'Point {n} removed',
  'editor.count': 'The polygon now has {count} points',
  'editor.selected': 'Selected point',
  'editor.notANumber': '{axis} was not changed: type a number',
  'editor.noPoint': 'No point',
  'editor.point': 'Point {n}',
  'editor.readout.undefined': 'undefined (the curve stands still)',
} as const;

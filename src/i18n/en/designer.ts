/** The designer strings. */
export default {
  'designer.grid': 'Grid',
  'designer.snap': 'Snap to grid',
  'designer.help.title': 'Keyboard shortcuts (?)',
  'designer.points': 'Points',
  'designer.video': 'Video',
  'designer.cards': 'The Points and Video cards',
  'designer.hints': 'Hints',
  'designer.dismissHint': 'Dismiss hint: {name}',
  'designer.dismissThis': 'Dismiss this hint',
  'designer.hint.drag': 'Drag a point to reshape the curve.',
  'designer.hint.drag.name': 'drag a point',
  'designer.hint.slider': 'Move h to change its shape.',
  'designer.hint.slider.name': 'move h',
  'designer.hint.figure': 'Open a figure under Figures, below.',
  'designer.hint.figure.name': 'open a figure',
} as const;

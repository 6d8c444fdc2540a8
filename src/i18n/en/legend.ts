/** The editor's legend and speed readout. */
export default {
  'legend.readout': 'compute {compute} · draw {draw} · {count} curve points',
  'legend.curveSame': 'limit curve, {label}',
  'legend.curveUnknown': 'limit curve (its continuity is not shown)',
  'legend.curve': 'limit curve',
  'legend.curveDiscontinuous': 'limit: not continuous, drawn as its exact points, unjoined',
  'legend.curveUnbounded': 'no limit curve: φ is not bounded (the points grow with the level)',
  'legend.polygon': 'control polygon',
  'legend.levels': 'level polygons',
  'legend.level0': 'level 0: the control polygon',
  'legend.levelFainter': 'level-{level} polygon (earlier levels fainter)',
  'legend.level': 'level-{level} polygon',
  'legend.comb': 'curvature comb',
  'legend.lost': 'convexity lost here',
  'legend.name': 'Editor legend',
} as const;

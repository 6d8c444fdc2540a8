// The chunk of what the page shows after its first frame: the Properties panel, the teaching panels under the
// editor, and the designer's Points and Video cards with the hover readout.
// The English of this chunk's views arrives with them.
import '../../i18n/late';
export { createProperties } from '../properties';
export { createLessonsPanel } from '../teach/lessonsPanel';
export { createAnalysisPanel } from '../teach/analysisPanel';
export { createShapePanel } from '../teach/shapePanel';
export { createHoverReadout } from '../designer/hoverReadout';
export { createPointsPanel } from '../designer/pointsPanel';
export { createRecorder } from '../designer/recorder';
export { createPanelOperator } from '../teach/panelOperator';

// The chunk of the toolbar's file tools, loaded on first use: the exports, Saved designs (with the offer to reopen
// closed tabs' designs) and the reading of an imported file.
// The English of this chunk's views arrives with them.
import '../../i18n/late';
export { exportJson } from '../../state/json';
export { curveSvgDocument } from './svgDocument';
export { drawingOf } from './drawingOf';
export { svgExportOf } from './exportSvg';
export { composeViewsPng } from './exportPng';
export { panelsPngOf } from './panelsPngOf';
export { createSavedDesigns } from './savedDesigns';
export { importFile } from './importFile';
export { createImportClient } from './importClient';
export { showRecoveryDialog } from '../tabs/recoveryDialog';
export { createCurveExportDialog } from '../exportCurve/dialog';

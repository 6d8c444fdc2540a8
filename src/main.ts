import { createHashWriter } from './state/hashWriter';
import { createDesignWrites } from './state/designWrites';
import { parseHash } from './state/hash';
import { createAutosave, startupDesign } from './state/persist';
import { initialState } from './state/defaults';
import { createStore } from './state/store';
import { spawnJobWorker, spawnWorker } from './worker/spawn';
import { createJobClient } from './worker/jobClient';
import { createComputeClient } from './worker/client';
import { createLocalCompute } from './worker/localCompute';
import { createLayout } from './ui/layout';
import { createEditor } from './ui/editor/editor';
import { createControls } from './ui/controls/controls';
import { createPhiChart } from './ui/charts/phiChart';
import { createMaskChart } from './ui/charts/maskChart';
import { createProperties } from './ui/properties';
import { createNotices } from './ui/notices';
import { bindShortcuts } from './ui/shortcuts';
import { createLatencyProbe } from './ui/latency';
import { createFramePredictor } from './ui/predictedFrame';
import { createFrameLoop } from './ui/frameLoop';
import { whenIdle } from './ui/idle';
import { createLessonsPanel } from './ui/teach/lessonsPanel';
import { createAnalysisPanel } from './ui/teach/analysisPanel';
import { createShapePanel } from './ui/teach/shapePanel';
import { createToolbar } from './ui/toolbar/toolbar';
import type { Dispatch, View } from './ui/view';

const storage = safeLocalStorage();
const startup = startupDesign(location.hash, storage);
const store = createStore(initialState(startup.design));
if (startup.notice) store.dispatch({ type: 'notify', kind: startup.notice.kind, text: startup.notice.text });

const latency = createLatencyProbe();
const predictor = createFramePredictor();
const dispatch: Dispatch = (action, event) => {
  if (event) latency.input(event.timeStamp);
  store.dispatch(action);
};

const layout = createLayout(document.getElementById('app')!);
const editor = createEditor(layout.editor, dispatch, { onViewChange: () => frameLoop.schedule(), getState: store.getState });
const properties = createProperties(layout.properties);
const teach = { dispatch, jobs: createJobClient(spawnJobWorker), editor, getState: store.getState };
// Drawn in the frame of each input; the panels after it, when the page is idle.
const views: View[] = [
  editor,
  createControls(layout.controls, dispatch, { onFit: () => editor.fit() }),
  createPhiChart(layout.phi),
  createMaskChart(layout.mask),
  createNotices(layout.notices, dispatch),
  createToolbar(layout.toolbar, {
    dispatch,
    getState: store.getState,
    getFrame: () => store.getState().frame.result,
    storage,
    views: { editor: layout.editor, phi: layout.phi, mask: layout.mask },
  }),
];
const panels: View[] = [
  properties,
  createLessonsPanel(layout.lessons.gallery, teach),
  createAnalysisPanel(layout.lessons.analysis, teach),
  createShapePanel(layout.lessons.shape, teach),
];

const client = createComputeClient({
  spawn: spawnWorker,
  onFrame: (result) => store.dispatch({ type: 'frameReceived', result }),
  onError: (error, { restarted }) => store.dispatch({ type: 'frameFailed', error, restarted }),
});
const frameLoop = createFrameLoop({
  store,
  client,
  local: createLocalCompute(),
  views,
  panels,
  view: () => ({ pixelsPerUnit: editor.pixelsPerUnit() }),
  latency,
  predictor,
  onDrawn: (ms) => properties.setDrawMs(ms),
});

const hashWriter = createHashWriter((hash) => history.replaceState(null, '', hash));
const autosave = createAutosave(storage, {
  delayMs: 400,
  onFault: (fault) => store.dispatch({ type: 'notify', kind: 'warning', text: fault.error }),
});
const designWrites = createDesignWrites({ hashWriter, autosave, whenIdle: (write) => whenIdle(write, 500), initial: store.getState() });
store.subscribe((state) => designWrites.update(state));

window.addEventListener('hashchange', () => {
  const parsed = parseHash(location.hash);
  if (parsed.ok) dispatch({ type: 'loadDesign', design: parsed.design });
  else dispatch({ type: 'notify', kind: 'error', text: `The link was not opened: ${parsed.error}` });
});
window.addEventListener('pagehide', () => designWrites.flush());
bindShortcuts(window, dispatch);

frameLoop.schedule();

function safeLocalStorage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

// A console API for researchers and for the end-to-end tests: read-only views of the state and the
// newest frame, and a fault hook that makes the compute worker crash.
Object.defineProperty(window, 'ripplet', {
  value: Object.freeze({
    state: () => store.getState(),
    frame: () => store.getState().frame.result,
    crashWorker: () => client.crash(),
  }),
});

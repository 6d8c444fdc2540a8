import { makeMask } from './core/index';
import { createHashWriter } from './state/hashWriter';
import { linkExtras } from './state/figures/link';
import { parseHash } from './state/hash';
import { resolveLevel, phiLevel } from './state/level';
import { createAutosave, startupDesign } from './state/persist';
import { initialState } from './state/defaults';
import { createStore } from './state/store';
import type { AppState, Design } from './state/types';
import { spawnJobWorker, spawnWorker } from './worker/spawn';
import { createJobClient } from './worker/jobClient';
import { createComputeClient } from './worker/client';
import type { FrameResult } from './worker/protocol';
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
import { createLessonsPanel } from './ui/teach/lessonsPanel';
import { createAnalysisPanel } from './ui/teach/analysisPanel';
import { createShapePanel } from './ui/teach/shapePanel';
import { createToolbar } from './ui/toolbar/toolbar';
import { createDesigner } from './ui/designer/designer';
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
const editor = createEditor(layout.editor, dispatch, { onViewChange: () => scheduleRender(), getState: store.getState });
const properties = createProperties(layout.properties);
const phiChart = createPhiChart(layout.phi);
const views: View[] = [
  editor,
  createControls(layout.controls, dispatch, { onFit: () => editor.fit() }),
  phiChart,
  createMaskChart(layout.mask),
  properties,
  createNotices(layout.notices, dispatch),
];
const teach = { dispatch, jobs: createJobClient(spawnJobWorker), editor, getState: store.getState };
views.push(
  createLessonsPanel(layout.lessons.gallery, teach),
  createAnalysisPanel(layout.lessons.analysis, teach),
  createShapePanel(layout.lessons.shape, teach),
);
views.push(
  createToolbar(layout.toolbar, {
    dispatch,
    getState: store.getState,
    getFrame: () => frame,
    storage,
    views: { editor: layout.editor, phi: layout.phi, mask: layout.mask },
  }),
);

views.push(
  ...createDesigner({
    dispatch,
    getState: store.getState,
    storage,
    editor,
    phiChart,
    regions: { editor: layout.editor, hints: layout.hints, tools: layout.tools, phi: layout.phi, mask: layout.mask },
  }),
);

let frame: FrameResult | null = null;
let frameId: number | null = null;
let lastError = '';
let lastWarning = '';
const client = createComputeClient({
  spawn: spawnWorker,
  onFrame(result) {
    frame = result;
    frameId = result.id;
    // The design draws again: the computation's last error no longer applies.
    if (lastError) {
      const stale = store.getState().notices.find((notice) => notice.kind === 'error' && notice.text === lastError);
      if (stale) store.dispatch({ type: 'dismiss', id: stale.id });
    }
    lastError = '';
    if (result.warning && result.warning !== lastWarning) store.dispatch({ type: 'notify', kind: 'warning', text: result.warning });
    lastWarning = result.warning ?? '';
    scheduleRender();
  },
  onError(message, { restarted }) {
    if (restarted) {
      // The worker was replaced; the design and the last frame stay, and the newest request is sent again.
      store.dispatch({ type: 'notify', kind: 'error', text: message });
      return;
    }
    frame = null;
    if (message !== lastError) store.dispatch({ type: 'notify', kind: 'error', text: message });
    lastError = message;
    scheduleRender();
  },
});

let sentKey = '';
let levelNote = '';
function requestFrame(state: AppState): void {
  const { design } = state;
  let mask;
  try {
    mask = makeMask(design.scheme);
  } catch {
    return;
  }
  const resolved = resolveLevel(design, editor.pixelsPerUnit(), mask);
  if ((resolved.note ?? '') !== levelNote) {
    levelNote = resolved.note ?? '';
    // Said after this dispatch has finished, not from inside the store's listener.
    if (resolved.note) queueMicrotask(() => store.dispatch({ type: 'notify', kind: 'info', text: `The level was lowered: ${resolved.note}.` }));
  }
  const key = `${JSON.stringify(design)}|${resolved.level}|${state.showLevels}`;
  if (key === sentKey) return;
  sentKey = key;
  const id = client.request({
    scheme: design.scheme,
    points: Float64Array.from(design.points.flat()),
    closed: design.closed,
    ends: design.ends,
    level: resolved.level,
    phiLevel: phiLevel(mask),
    levels: state.showLevels ? Math.min(resolved.level, 6) : 0,
  });
  latency.requested(id);
  predictor.requested(id, design);
}

let renderScheduled = false;
let drawnFrame: FrameResult | null = null;
function scheduleRender(): void {
  if (renderScheduled) return;
  renderScheduled = true;
  requestAnimationFrame(render);
}

function render(): void {
  renderScheduled = false;
  const state = store.getState();
  const start = performance.now();
  // A drag of one point is drawn now, from the last frame shifted by linearity; the worker's frame replaces it.
  const predicted = predictor.predict(frame, state);
  for (const view of views) view.render(state, predicted?.frame ?? frame);
  properties.setDrawMs?.(performance.now() - start);
  latency.drawn(predicted?.newestId ?? frameId);
  // No view keeps a frame's arrays after drawing a newer one, so the old curve buffers go back to the worker
  // (only the worker's: a predicted curve is the main thread's own array).
  if (drawnFrame && drawnFrame !== frame) client.recycle(drawnFrame);
  drawnFrame = frame;
  // A zoom changes the auto level; asking again is free when nothing changed.
  requestFrame(state);
}

const hashWriter = createHashWriter((hash) => history.replaceState(null, '', hash));
const autosave = createAutosave(storage, {
  delayMs: 400,
  onFault: (fault) => store.dispatch({ type: 'notify', kind: 'warning', text: fault.error }),
});
let lastDesign: Design | null = null;
let lastLink = '';
store.subscribe((state) => {
  const extras = linkExtras(state);
  const link = `${extras.figure}|${extras.sweep?.join(',')}`;
  if (state.design !== lastDesign || link !== lastLink) {
    hashWriter.update(state.design, extras);
    lastLink = link;
  }
  if (state.design !== lastDesign) {
    lastDesign = state.design;
    autosave.save(state.design);
  }
  requestFrame(state);
  scheduleRender();
});

window.addEventListener('hashchange', () => {
  const parsed = parseHash(location.hash);
  if (parsed.ok) dispatch({ type: 'loadDesign', design: parsed.design });
  else dispatch({ type: 'notify', kind: 'error', text: `The link was not opened: ${parsed.error}` });
});
window.addEventListener('pagehide', () => {
  hashWriter.flush();
  autosave.flush();
});
bindShortcuts(window, dispatch);

requestFrame(store.getState());
scheduleRender();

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
    frame: () => frame,
    crashWorker: () => client.crash(),
  }),
});

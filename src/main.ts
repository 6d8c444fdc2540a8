import { createHashWriter } from './state/hashWriter';
import { createDesignWrites } from './state/designWrites';
import { currentExtras } from './state/link/link';
import { startupDesign } from './state/persist';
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
import { createNotices } from './ui/notices';
import { bindShortcuts } from './ui/shortcuts';
import { createLatencyProbe } from './ui/latency';
import { createInputOrigin } from './ui/inputOrigin';
import { createFramePredictor } from './ui/predictedFrame';
import { createFrameLoop, type FrameLoop } from './ui/frameLoop';
import { whenQuiet } from './ui/idle';
import { createEditorLegend } from './ui/teach/editorLegend';
import { createToolbar } from './ui/toolbar/toolbar';
import { createDesigner } from './ui/designer/designer';
import { splitViewOptions } from './state/viewOptions';
import { createModes } from './ui/modes/modes';
import { pageStorage } from './ui/modes/pageStorage';
import { createViewLink } from './ui/modes/viewLink';
import { keepDrawingWhenPrinted } from './ui/modes/print';
import { registerServiceWorker } from './ui/offline';
import { createLazyCompareSide } from './ui/compare/lazyCompareSide';
import { createDetailPanels } from './ui/lazy/detailPanels';
import { holdPaintUntil, loadForStart, preloadAfterFirstFrame } from './ui/lazy/startChunks';
import { createCompareToggle } from './ui/compare/compareToggle';
import { connectLinkSync } from './ui/link/linkSync';
import { connectTabSession } from './ui/tabs/tabSession';
import { createLazyNonVisual } from './ui/nonvisual/lazyNonVisual';
import { createSkipLinks } from './ui/nonvisual/skipLinks';
import type { Dispatch, View } from './ui/view';
import { createCourseViews } from './ui/course/courseViews';
import { createLessonsButton } from './ui/course/lessonsButton';
import { connectCourse } from './ui/course/courseLink';
import { createLessonDeferral, holdsPackedLesson } from './ui/course/deferredLesson';
import { activateLocale, resolveLocale } from './i18n/locales';
import { locale, t } from './i18n/catalog';
import { langOfLink } from './state/link/langKey';

// The page's words are chosen before anything says one: lang= in the link, then the browser's languages, then English.
await activateLocale(resolveLocale(langOfLink(location.hash), navigator.languages)).catch(() => activateLocale('en'));
document.documentElement.lang = locale();
document.title = t('app.title');

// The view keys (present, embed) are split off the link first: the design's reader never sees them.
const link = splitViewOptions(location.hash);
const storage = pageStorage(window, link.view.embed);
// A link with a packed lesson opens whole once the lesson is unpacked, or not at all (ui/course/deferredLesson.ts).
const packedStart = holdsPackedLesson(link.rest);
const startup = startupDesign(packedStart ? '' : link.rest, storage);
const initial = initialState(startup.design);
const store = createStore({ ...initial, view: { ...initial.view, ...link.view, ...(link.lang === undefined ? {} : { lang: link.lang }) } });
if (startup.notice) store.dispatch({ type: 'notices/notify', kind: startup.notice.kind, text: startup.notice.text });
if (link.error) store.dispatch({ type: 'notices/notify', kind: 'warning', text: t('notices.viewNotApplied', { error: link.error }) });
const viewLink = createViewLink(window, link.view);
const startChunks = loadForStart(store.getState(), startup.extras);

const latency = createLatencyProbe();
const inputOrigin = createInputOrigin(window);
const predictor = createFramePredictor();
// Where the newest input came from: a chart that may wait a frame does not while it is the one in use.
let inputTarget: EventTarget | null = null;
const dispatch: Dispatch = (action, event) => {
  if (event) {
    latency.input(inputOrigin(event));
    inputTarget = event.target;
  }
  store.dispatch(action);
};

// The page is built in tasks of its own after the module's evaluation, a few views in each, and drawn first over a
// few frames (ui/frameLoop.ts): together they made long tasks at load. It is hidden until every view has been drawn,
// so that no half-built page is painted and nothing shifts.
const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));
await nextTask();

const root = document.getElementById('app')!;
root.style.visibility = 'hidden';
const layout = createLayout(root);
await nextTask();

// The editor's resize observer may fire between the building's tasks, before the frame loop exists.
let frameLoop: FrameLoop | null = null;
let firstDrawn = (): void => {};
const drawnOnce = new Promise<void>((resolve) => (firstDrawn = resolve));
const editor = createEditor(layout.editor, dispatch, { onViewChange: () => frameLoop?.schedule(), getState: store.getState });
const editorLegend = createEditorLegend(layout.editor);
const phiChart = createPhiChart(layout.phi);
await nextTask();

const notifyError = (text: string): void => dispatch({ type: 'notices/notify', kind: 'error', text });
// A worker may be started from a listener's work: the notice waits for the microtask after it.
const workerFallback = (reason: string): void =>
  queueMicrotask(() => dispatch({ type: 'notices/notify', kind: 'warning', cause: 'worker-fallback', text: t('notices.workerFallback', { reason }) }));
const spawnFrames = () => spawnWorker(workerFallback);
const jobs = createJobClient(() => spawnJobWorker(workerFallback));
const compare = createLazyCompareSide(layout, { store, dispatch, spawn: spawnFrames, jobs, notify: notifyError });
const teach = { dispatch, jobs, editor, getState: store.getState, figureSlot: layout.figure };
// Drawn in the frame of each input (φ and the mask in the next one when the frame is full); the panels after it, when the page is idle.
const maskChart = createMaskChart(layout.mask, dispatch);
const views: View[] = [
  editor,
  compare,
  createControls(layout.controls, dispatch, {
    onFit: () => {
      editor.fit();
      compare.fit();
    },
  }),
  phiChart,
  maskChart,
  createNotices(layout.notices, dispatch),
];
await nextTask();

views.push(
  createToolbar(layout.toolbar, {
    dispatch,
    getState: store.getState,
    getFrame: () => store.getState().frame.result,
    storage,
    onLoad: () => editor.requestFit(),
    views: { editor: layout.editor, phi: layout.phi, mask: layout.mask },
    onLanguage: () => {
      // The link and the autosave hold the state: written now, they bring it back in the new language.
      hashWriter.update(store.getState().design, currentExtras(store.getState()));
      hashWriter.flush();
      designWrites.flush();
      location.reload();
    },
  }),
);
const course = createCourseViews(layout, { dispatch, getState: store.getState });
createLessonsButton(layout.toolbar, course.openList);
const panels: View[] = [editorLegend, ...course.views, ...createDetailPanels(layout, teach, { atOnce: startChunks !== null }), createLazyNonVisual(layout, editor, notifyError)];
createSkipLinks(layout.app, layout);
await nextTask();

// After the toolbar's own groups: its View group (Present, Embed) comes last, and Compare joins it.
const modes = createModes(layout, { dispatch, getState: store.getState });
views.push(modes, createCompareToggle([modes.buttonGroups.toolbar, modes.buttonGroups.present], { dispatch, getState: store.getState }));
await nextTask();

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
await nextTask();

const client = createComputeClient({
  spawn: spawnFrames,
  onFrame: (result) => store.dispatch({ type: 'frame/received', result }),
  onError: (error, { restarted }) => store.dispatch({ type: 'frame/failed', error, restarted }),
});
const loop = createFrameLoop({
  store,
  client,
  local: createLocalCompute(),
  views,
  deferrable: [phiChart, maskChart],
  touched: () => (!(inputTarget instanceof Node) ? null : layout.mask.contains(inputTarget) ? maskChart : layout.phi.contains(inputTarget) ? phiChart : null),
  panels,
  view: () => ({ pixelsPerUnit: editor.pixelsPerUnit() }),
  latency,
  predictor,
  onDrawn: (ms) => editorLegend.setDrawMs(ms),
  // Shown in the frame that draws its last view: nothing is drawn after the curve that the page does not show.
  onFirstDrawn: () => firstDrawn(),
});
frameLoop = loop;

const hashWriter = createHashWriter((hash) => history.replaceState(null, '', viewLink.withView(hash)));
const tabs = connectTabSession(window, { store, dispatch, storage, startup });
const designWrites = createDesignWrites({ hashWriter, autosave: tabs.autosave, whenIdle: (write) => whenQuiet(write, 1000), initial: store.getState() });
store.subscribe((state) => designWrites.update(state));
// A page opened without a link has no design in its address yet: a view key must not stand there alone.
store.subscribe((state) => {
  if (viewLink.update(state.view)) hashWriter.update(state.design, currentExtras(state));
});
tabs.beforeClose(() => designWrites.flush());
const lessons = connectCourse(window, store, dispatch);
const deferral = createLessonDeferral(window, store, dispatch, packedStart ? link.rest : null);
connectLinkSync(window, store, dispatch, startup.extras ?? null, storage, deferral);
bindShortcuts(window, dispatch);
// An embed talks to the page that frames it (docs/embed.md): ripplet:ready once its code is here, then get, set, changed.
if (link.view.embed) void import('./ui/embed/messageBridge').then(({ connectMessageBridge }) => connectMessageBridge(window, { store, dispatch, origins: link.view.origin }));
keepDrawingWhenPrinted(layout.editor);
registerServiceWorker(window, () =>
  dispatch({ type: 'notices/notify', kind: 'warning', cause: 'new-build', action: 'reload', text: t('offline.newVersion') }),
);

// The first frame is computed in tasks of its own, between the page's building and the frame that draws it: the
// mask's properties, φ, then the curve.
const computeFirstFrame = (): void => {
  if (loop.warm()) {
    setTimeout(computeFirstFrame, 0);
    return;
  }
  loop.prepare();
  loop.schedule();
};
setTimeout(computeFirstFrame, 0);
const lessonStart = [startChunks, lessons.ready(), deferral.pending()].filter((wait) => wait !== null);
// What a link's first frame waits for is drawn again once it is here; the page alone needs nothing more.
holdPaintUntil(root, Promise.all([drawnOnce, ...lessonStart]).then(() => {}), lessonStart.length === 0 ? () => {} : () => loop.schedule());
preloadAfterFirstFrame();

// A console API for researchers and for the end-to-end tests: read-only views of the state and the
// newest frame, and a fault hook that makes the compute worker crash.
Object.defineProperty(window, 'ripplet', {
  value: Object.freeze({
    state: () => store.getState(),
    frame: () => store.getState().frame.result,
    tabsChecked: () => tabs.checked,
    crashWorker: () => client.crash(),
    crashCompareWorker: () => compare.crash(),
  }),
});

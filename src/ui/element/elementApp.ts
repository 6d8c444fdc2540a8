import { t } from '../../i18n/catalog';
import { initialState } from '../../state/defaults';
import { patchActions, readPatch } from '../../state/embed/designPatch';
import { createStore, type Store } from '../../state/store';
import type { Action } from '../../state/types';
import { createComputeClient } from '../../worker/client';
import { createLocalCompute } from '../../worker/localCompute';
import { spawnWorker } from '../../worker/spawn';
import { createControls } from '../controls/controls';
import { createEditor } from '../editor/editor';
import { createFrameLoop } from '../frameLoop';
import { createInputOrigin } from '../inputOrigin';
import { createLatencyProbe } from '../latency';
import { createNotices } from '../notices';
import { createFramePredictor } from '../predictedFrame';
import type { Dispatch } from '../view';

/** What a read-only element still lets through: selecting a point, the notices and the display toggle. */
const READONLY_ALLOWED: ReadonlySet<Action['type']> = new Set(['selection/select', 'notices/notify', 'notices/resolve', 'notices/dismiss', 'view/setShowLevels']);

export interface ElementApp {
  readonly store: Store;
  /** The frame: data-readonly goes on it. */
  readonly root: HTMLElement;
  readonly controls: HTMLElement;
  /** Applies a partial design (the attributes' names) as one undo step; says why when it is refused. */
  apply(patch: Readonly<Record<string, unknown>>): string | null;
  setReadonly(on: boolean): void;
}

/**
 * One live editor in a shadow root: its own store, frame loop and compute worker, and the app's own views (the
 * editor, the controls, the notices). On a page of another origin, where a worker of this site may not start,
 * frames are computed on the page's thread, within the same limits, without a notice: its reader can do nothing
 * about it.
 */
export function createElementApp(shadow: ShadowRoot, attributes: Readonly<Record<string, string>>): ElementApp {
  const doc = shadow.ownerDocument;
  const root = doc.createElement('div');
  root.className = 'ripplet-element';
  const region = (className: string, label: string): HTMLElement => {
    const node = doc.createElement('section');
    node.className = className;
    node.setAttribute('aria-label', label);
    root.append(node);
    return node;
  };
  const editorRegion = region('editor', t('element.region.editor'));
  const controlsRegion = region('panel controls', t('element.region.controls'));
  const noticesRegion = doc.createElement('div');
  noticesRegion.className = 'notices';
  root.append(noticesRegion);
  shadow.append(root);

  // The attributes the element starts with are its design, not a step to undo.
  const start = readPatch(initialState(), attributes);
  const store = createStore(initialState(start.ok ? start.design : undefined));
  const latency = createLatencyProbe();
  const inputOrigin = createInputOrigin(shadow);
  let readonly = false;
  const dispatch: Dispatch = (action, event) => {
    if (readonly && !READONLY_ALLOWED.has(action.type)) return;
    if (event) latency.input(inputOrigin(event));
    store.dispatch(action);
  };
  const editor = createEditor(editorRegion, dispatch, { onViewChange: () => frameLoop.schedule(), getState: store.getState });
  const views = [
    editor,
    createControls(controlsRegion, dispatch, { onFit: () => editor.fit() }),
    createNotices(noticesRegion, dispatch),
  ];
  const client = createComputeClient({
    spawn: () => spawnWorker(),
    onFrame: (result) => store.dispatch({ type: 'frame/received', result }),
    onError: (error, { restarted }) => store.dispatch({ type: 'frame/failed', error, restarted }),
  });
  const frameLoop = createFrameLoop({
    store,
    client,
    local: createLocalCompute(),
    views,
    panels: [],
    view: () => ({ pixelsPerUnit: editor.pixelsPerUnit() }),
    latency,
    predictor: createFramePredictor(),
  });
  frameLoop.schedule();

  const refused = (reason: string): string => {
    store.dispatch({ type: 'notices/notify', kind: 'error', cause: 'element-attributes', text: t('element.notAppliedAttributes', { reason }) });
    return reason;
  };
  if (start.ok) for (const action of patchActions(store.getState(), start)) store.dispatch(action);
  else refused(start.error);

  return {
    store,
    root,
    controls: controlsRegion,
    apply(patch) {
      const read = readPatch(store.getState(), patch);
      if (!read.ok) return refused(read.error);
      store.dispatch({ type: 'notices/resolve', cause: 'element-attributes' });
      const actions = patchActions(store.getState(), read);
      for (const action of actions) store.dispatch(action);
      if (actions.some((action) => action.type === 'design/load')) editor.requestFit();
      return null;
    },
    setReadonly(on) {
      readonly = on;
      if (on) root.dataset.readonly = '';
      else delete root.dataset.readonly;
    },
  };
}

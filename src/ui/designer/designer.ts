import { HINTS, type HintId } from '../../state/designer/index';
import { loadPrefs, savePrefs, type DesignerPrefs } from '../../state/designer/prefs';
import type { KeyValueStorage } from '../../state/storage';
import type { AppState } from '../../state/types';
import type { PhiChartView } from '../charts/phiChart';
import { setFlag } from '../draw/domWrites';
import { labelledCheckbox } from '../dom';
import type { EditorView } from '../editor/editor';
import type { Dispatch, View } from '../view';
import { createAnnouncer } from './announcer';
import { createCoordinateFields } from './coordinateFields';
import { gridStep, snapToGrid } from './grid';
import { createGridLayer } from './gridLayer';
import { createImportedLayer } from './importedLayer';
import { createHints } from './hints';
import { bindHelpKey } from './helpKey';
import { createDesignerTools } from './lazyTools';
import type { ShortcutsDialog } from './shortcutsDialog';
import { t } from '../../i18n/catalog';

export interface DesignerOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  readonly storage: KeyValueStorage | null;
  readonly editor: EditorView;
  readonly phiChart: PhiChartView;
  readonly regions: {
    readonly editor: HTMLElement;
    readonly hints: HTMLElement;
    readonly tools: HTMLElement;
    readonly phi: HTMLElement;
    readonly mask: HTMLElement;
  };
}

/** Whether the page is shown inside another (an iframe, or embed=1 / present=1 in the link): no hints then. */
export function isEmbedded(win: Window, state: AppState): boolean {
  if (state.view.embed || state.view.present) return true;
  try {
    return win.self !== win.top;
  } catch {
    return true;
  }
}

/**
 * The designer's bench: coordinate boxes, Grid and Snap to grid and the shortcuts button above the drawing,
 * the first-visit hints under the toolbar, the grid, the hover readout, the Points and Video cards, and "?" for the shortcuts.
 * Returns its views, to be drawn after the editor and the φ chart.
 */
export function createDesigner(options: DesignerOptions): View[] {
  const { dispatch, getState, editor, regions } = options;
  const doc = regions.editor.ownerDocument;
  const win = doc.defaultView ?? window;
  const embedded = isEmbedded(win, getState());

  const bar = doc.createElement('div');
  bar.className = 'editor-strip designer-bar';
  regions.editor.prepend(bar);
  const coordinates = createCoordinateFields(bar, dispatch, getState);
  const toggles = doc.createElement('div');
  toggles.className = 'designer-toggles';
  bar.append(toggles);
  const grid = labelledCheckbox(toggles, t('designer.grid'));
  const snap = labelledCheckbox(toggles, t('designer.snap'));
  grid.addEventListener('change', (event) => dispatch({ type: 'designer/setGrid', on: grid.checked }, event));
  snap.addEventListener('change', (event) => dispatch({ type: 'designer/setSnap', on: snap.checked }, event));
  // The dialog is built, and its code loaded, the first time it is asked for.
  let dialog: Promise<ShortcutsDialog> | null = null;
  let shown: ShortcutsDialog | null = null;
  const openHelp = (): void => {
    dialog ??= import('./shortcutsDialog').then(({ createShortcutsDialog }) => (shown = createShortcutsDialog(doc.body)));
    void dialog.then((d) => d.open());
  };
  const help = doc.createElement('button');
  help.type = 'button';
  help.className = 'designer-help';
  help.textContent = '?';
  // Named "?" as the key that opens the dialog; the title says what it is, and becomes the button's description.
  help.title = t('designer.help.title');
  help.addEventListener('click', openHelp);
  toggles.append(help);
  bindHelpKey(win, openHelp, () => shown?.element.open === true);

  const hints = createHints(regions.hints, dispatch);

  // Alt held during a drag (or a double-click) places the point freely.
  editor.setSnap((point, event) => {
    const alt = (event as Partial<MouseEvent>).altKey === true;
    return getState().designer.snap && !alt ? snapToGrid(point, gridStep(editor.pixelsPerUnit())) : point;
  });

  const prefs = loadPrefs(options.storage);
  if (prefs.grid) dispatch({ type: 'designer/setGrid', on: true });
  if (prefs.snap) dispatch({ type: 'designer/setSnap', on: true });
  const offered: readonly HintId[] = embedded ? [] : HINTS.filter((hint) => !prefs.dismissed.includes(hint));
  dispatch({ type: 'designer/showHints', hints: offered });
  // Drawn now, before the first frame: the editor frames the points in the room the bar leaves it.
  coordinates.render(getState(), null);
  hints.render(getState(), null);
  let saved: DesignerPrefs = prefs;

  const views: View[] = [coordinates, hints, createAnnouncer(regions.editor), createGridLayer(editor), createImportedLayer(editor), createDesignerTools(options)];

  return [
    ...views,
    {
      render(state) {
        setFlag(grid, 'checked', state.designer.grid);
        setFlag(snap, 'checked', state.designer.snap);
        const dismissed = HINTS.filter((hint) => prefs.dismissed.includes(hint) || (offered.includes(hint) && !state.designer.hints.includes(hint)));
        const next = { grid: state.designer.grid, snap: state.designer.snap, dismissed };
        if (next.grid !== saved.grid || next.snap !== saved.snap || next.dismissed.length !== saved.dismissed.length) {
          saved = next;
          savePrefs(options.storage, next);
        }
      },
    },
  ];
}

import { designsEqual } from '../../state/design';
import { stateLink } from '../../state/link/link';
import { keepReplacedDesign } from '../../state/link/keepReplaced';
import type { KeyValueStorage } from '../../state/persist';
import type { AppState, Design } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { Dispatch, View } from '../view';
import { createLinkCopier, linkWithHash, type Notify } from './copyLink';
import { downloadBlob, downloadText } from './download';
import { exportFileName } from './fileName';
import { createJsonImport } from './importJsonFile';
import type { SavedDesignsDialog } from './savedDesigns';
import { exportPalette, withLightTheme } from '../theme';
import { textButton } from '../dom';
import { fileToolsChunk } from '../lazy/chunks';
import { withChunk } from '../lazy/withChunk';
import { setFlag } from '../draw/domWrites';
import { createMoreMenu } from './moreMenu';
import { t } from '../../i18n/catalog';
import type { CurveExportDialog } from '../exportCurve/dialog';
import { createLanguageMenu } from './languageMenu';

export interface ToolbarOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  /** The newest computed frame, or null while none is available. */
  readonly getFrame: () => FrameResult | null;
  readonly storage: KeyValueStorage | null;
  /** Called after a design from a file or the saved designs was opened: the editor frames it. */
  readonly onLoad?: () => void;
  /** The containers of the three views that Export PNG composes. */
  readonly views: { readonly editor: HTMLElement; readonly phi: HTMLElement; readonly mask: HTMLElement };
  /** Shows the page in the language the state now asks for (main.ts: writes the link and reloads). */
  readonly onLanguage?: () => void;
}

/** Whether there is a step to undo: an earlier design, or a gesture that changed something. */
function canUndo(state: AppState): boolean {
  const { past, gestureStart } = state.history;
  return past.length > 0 || (gestureStart !== null && !designsEqual(gestureStart, state.design));
}

/**
 * The header's toolbar: Undo, Redo, the three exports, Import JSON (also by dropping a file on the page),
 * Copy link and Saved designs. Every failure becomes a notice; none changes the design.
 */
export function createToolbar(container: HTMLElement, options: ToolbarOptions): View {
  const { dispatch, getState, getFrame } = options;
  const doc = container.ownerDocument;
  const notify: Notify = (kind, text) => dispatch({ type: 'notices/notify', kind, text });
  // Their code arrives after the first frame (fileTools.ts); a click before then waits for it.
  const withTools = (what: string, use: (tools: Awaited<ReturnType<typeof fileToolsChunk.load>>) => void): void =>
    withChunk(fileToolsChunk, what, (text) => notify('error', text), use);
  const load = (design: Design, from: string): void => {
    // One notice says it was opened and what became of the previous design's pins, sweep and figure.
    dispatch({ type: 'design/load', design, source: `'${from}'` });
    options.onLoad?.();
  };

  // fold: from which width the group goes under More (toolbar.css); the Edit group never does.
  const group = (label: string, fold?: 'narrow'): HTMLElement => {
    const node = doc.createElement('div');
    node.className = 'toolbar-group';
    if (fold !== undefined) node.dataset.fold = fold;
    node.setAttribute('role', 'group');
    node.setAttribute('aria-label', label);
    container.append(node);
    return node;
  };
  const button = (parent: HTMLElement, text: string, title: string, onClick: (event: MouseEvent) => void): HTMLButtonElement => {
    const node = textButton(parent, text, undefined, onClick);
    node.title = title;
    return node;
  };

  const edit = group(t('toolbar.group.edit'));
  const undo = button(edit, t('toolbar.undo'), t('toolbar.undo.title'), (event) => dispatch({ type: 'history/undo' }, event));
  const redo = button(edit, t('toolbar.redo'), t('toolbar.redo.title'), (event) => dispatch({ type: 'history/redo' }, event));

  // New is a file's action, as in any editor: on a narrow screen it waits under More with the others.
  const files = group(t('toolbar.group.files'), 'narrow');
  const fresh = button(files, t('toolbar.new'), t('toolbar.new.title'), (event) => {
    dispatch({ type: 'design/new' }, event);
    options.onLoad?.();
  });
  fresh.setAttribute('aria-label', t('toolbar.new.name'));
  button(files, t('toolbar.exportJson'), t('toolbar.exportJson.title'), () => withTools(t('toolbar.exportJson.what'), ({ exportJson }) => {
    const frame = getFrame();
    if (frame === null) return notify('warning', t('toolbar.nothingExported', { reason: t('toolbar.notComputed') }));
    const { design, compare } = getState();
    downloadText(doc, exportJson(design, frame, compare.frame.result), exportFileName(design.scheme, 'json'), 'application/json');
  }));
  button(files, t('toolbar.exportSvg'), t('toolbar.exportSvg.title'), () => withTools(t('toolbar.exportSvg.what'), ({ svgExportOf }) => {
    const state = getState();
    const frame = getFrame();
    const link = linkWithHash(doc.location, stateLink(state));
    void svgExportOf(state, frame, link, exportPalette(doc), doc).then((svg) => {
      downloadText(doc, svg, exportFileName(state.design.scheme, 'svg'), 'image/svg+xml');
      if (frame === null) notify('warning', t('toolbar.svgPolygonOnly', { reason: t('toolbar.notComputed') }));
    });
  }));
  let curveDialog: CurveExportDialog | null = null;
  button(files, t('exportCurve.button'), t('exportCurve.buttonTitle'), () => withTools(t('exportCurve.title'), ({ createCurveExportDialog }) => {
    curveDialog ??= createCurveExportDialog(doc.body, { getState, palette: () => exportPalette(doc) });
    curveDialog.open();
  }));
  const png = button(files, t('toolbar.exportPng'), t('toolbar.exportPng.title'), () => withTools(t('toolbar.exportPng.what'), ({ composeViewsPng, panelsPngOf }) => {
    const svgs = [options.views.editor, options.views.phi, options.views.mask].map((view) => view.querySelector('svg'));
    const [editor, ...charts] = svgs;
    if (!editor || charts.some((chart) => chart === null)) return notify('error', t('toolbar.viewMissing'));
    const name = exportFileName(getState().design.scheme, 'png');
    png.disabled = true;
    const legend = [...options.views.editor.querySelectorAll<HTMLLIElement>('.editor-legend-list li')].flatMap((item) => {
      const sample = item.querySelector('svg');
      return sample === null ? [] : [{ sample, label: item.textContent ?? '' }];
    });
    // The views' styles are copied before the first await: in the light theme, for a picture on white.
    (panelsPngOf(getState(), doc) ?? withLightTheme(doc, () => composeViewsPng(editor, charts as SVGSVGElement[], legend)))
      .then((blob) => downloadBlob(doc, blob, name))
      .catch((error: unknown) => notify('error', t('toolbar.pngFailed', { error: error instanceof Error ? error.message : String(error) })))
      .finally(() => {
        png.disabled = false;
      });
  }));
  const importButton = button(files, t('toolbar.importJson'), t('toolbar.importJson.title'), () => {});
  // A file opened over an edited design keeps that design in Saved designs first, as a pasted link does.
  const loadFile = (design: Design, from: string): void => {
    const kept = keepReplacedDesign(options.storage, getState().design, design, { opened: `'${from}'`, name: t('toolbar.beforeFile') });
    load(design, from);
    if (kept !== null) dispatch({ type: 'notices/notify', kind: kept.kind, text: kept.text, cause: 'link-replaced' });
  };
  createJsonImport(importButton, doc.defaultView ?? window, { notify, load: loadFile });

  const share = group(t('toolbar.group.share'), 'narrow');
  button(share, t('toolbar.copyLink'), t('toolbar.copyLink.title'), () => copy(linkWithHash(doc.location, stateLink(getState()))));
  const copy = createLinkCopier(share, notify);
  let saved: SavedDesignsDialog | null = null;
  fileToolsChunk.whenLoaded(({ createSavedDesigns }) => {
    saved = createSavedDesigns(doc.body, { storage: options.storage, notify, current: () => getState().design, load });
  });
  button(share, t('toolbar.savedDesigns'), t('toolbar.savedDesigns.title'), () => withTools(t('toolbar.savedDesigns'), () => saved?.open()));
  const language = createLanguageMenu(group(t('toolbar.group.language'), 'narrow'), dispatch, () => options.onLanguage?.());
  const more = createMoreMenu(container);

  return {
    render(state) {
      more.keepLast();
      language.render(state);
      setFlag(undo, 'disabled', !canUndo(state));
      setFlag(redo, 'disabled', state.history.future.length === 0);
    },
  };
}

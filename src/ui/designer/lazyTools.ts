import type { AppState } from '../../state/types';
import type { PhiChartView } from '../charts/phiChart';
import type { EditorView } from '../editor/editor';
import { detailsChunk } from '../lazy/chunks';
import { lazyView } from '../lazy/lazyView';
import type { Dispatch, View } from '../view';
import { block } from '../dom';
import { foldCard } from '../fold';
import { t } from '../../i18n/catalog';

export interface DesignerToolsOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  readonly editor: EditorView;
  readonly phiChart: PhiChartView;
  readonly regions: { readonly editor: HTMLElement; readonly tools: HTMLElement; readonly phi: HTMLElement; readonly mask: HTMLElement };
}

/** The hover readout and the Points and Video cards, built when their chunk (detailsChunk) arrives after the first frame. */
export function createDesignerTools(options: DesignerToolsOptions): View {
  const { dispatch, getState, editor, regions } = options;
  // The cards and their headings stand from the start, so that the page does not grow when their code arrives.
  const card = (className: string, title: string): HTMLElement => {
    const node = block(regions.tools, `designer-card ${className}`, 'section');
    foldCard(node, title, { headingClass: 'designer-heading', closedWhenNarrow: true });
    return node;
  };
  const points = card('points-card', t('designer.points'));
  const video = card('video-card', t('designer.video'));
  return lazyView({
    chunk: detailsChunk,
    what: t('designer.cards'),
    container: regions.tools,
    build(module) {
      const views = [
        module.createHoverReadout(regions.editor, editor, options.phiChart, dispatch),
        module.createPointsPanel(points, { dispatch, getState, fit: () => editor.fit() }),
      ];
      module.createRecorder(video, { dispatch, getState, views: { editor: regions.editor, phi: regions.phi, mask: regions.mask } });
      return {
        render(state, frame) {
          for (const view of views) view.render(state, frame);
        },
      };
    },
  });
}

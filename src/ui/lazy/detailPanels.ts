import type { Layout } from '../layout';
import type { TeachContext } from '../teach/context';
import type { View } from '../view';
import { detailsChunk } from './chunks';
import { lazyView } from './lazyView';
import { t } from '../../i18n/catalog';

type Details = Awaited<ReturnType<typeof detailsChunk.load>>;

/**
 * The panels drawn when the page is idle (frameLoop's panels): the properties, the figures, function and B-basis,
 * and the shape checks, each built in its own region after their chunk has arrived: each in an idle task of its own,
 * or all at once when the first frame waits for them (`atOnce`: a link with a figure or a sweep).
 */
export function createDetailPanels(layout: Layout, teach: TeachContext, options: { readonly atOnce: boolean }): View[] {
  const panel = (what: string, container: HTMLElement, build: (module: Details) => View): View =>
    lazyView({ chunk: detailsChunk, what, container, build, atOnce: options.atOnce });
  const { gallery, analysis, shape } = layout.lessons;
  return [
    panel(t('layout.panel.properties'), layout.properties, (m) => m.createProperties(layout.properties)),
    panel(t('layout.panel.figures'), gallery, (m) => m.createLessonsPanel(gallery, teach)),
    panel(t('layout.panel.analysis'), analysis, (m) => m.createAnalysisPanel(analysis, teach)),
    panel(t('layout.panel.shape'), shape, (m) => m.createShapePanel(shape, teach)),
    panel(t('layout.panel.operator'), layout.editor, (m) => m.createPanelOperator(layout.editor, teach, { name: (state) => (state.design.compare === undefined ? t('layout.operator.figure') : t('layout.operator.left')), channel: 'panel-operator', panel: 'left' })),
  ];
}

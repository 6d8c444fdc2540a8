import type { Layout } from '../layout';
import type { TeachContext } from '../teach/context';
import type { View } from '../view';
import { detailsChunk } from './chunks';
import { lazyView } from './lazyView';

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
    panel('The Properties panel', layout.properties, (m) => m.createProperties(layout.properties)),
    panel('The Figures panel', gallery, (m) => m.createLessonsPanel(gallery, teach)),
    panel('The Function and B-basis panel', analysis, (m) => m.createAnalysisPanel(analysis, teach)),
    panel('The Shape checks panel', shape, (m) => m.createShapePanel(shape, teach)),
    panel('The figure’s S f chart', layout.editor, (m) => m.createPanelOperator(layout.editor, teach, { name: 'Operator S f (left)', channel: 'panel-operator', panel: 'left' })),
  ];
}

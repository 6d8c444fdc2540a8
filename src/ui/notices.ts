import { select, type Selection } from 'd3-selection';
import type { Notice } from '../state/types';
import type { Dispatch, View } from './view';

/** Info notices leave by themselves after this long; warnings and errors stay until dismissed. */
const INFO_MS = 8000;

/**
 * The state's notices: errors in a role="alert" region, info and warnings in a polite role="status" region,
 * each with a Dismiss button. The regions exist from the start, so that screen readers announce additions.
 */
export function createNotices(container: HTMLElement, dispatch: Dispatch): View {
  // One stack floating over the page, so that notices never push the editor down.
  const root = select(container).append('div').attr('class', 'notice-stack');
  const alerts = root.append('div').attr('class', 'notice-region notice-alerts').attr('role', 'alert');
  const status = root
    .append('div')
    .attr('class', 'notice-region notice-status')
    .attr('role', 'status')
    .attr('aria-live', 'polite');
  const timers = new Map<number, ReturnType<typeof setTimeout>>();

  const draw = (region: Selection<HTMLDivElement, unknown, null, undefined>, notices: readonly Notice[]): void => {
    region
      .selectAll<HTMLDivElement, Notice>('div.notice')
      .data(notices, (d) => String(d.id))
      .join((enter) => {
        const notice = enter.append('div').attr('class', (d) => `notice notice-${d.kind}`).attr('data-kind', (d) => d.kind);
        notice.append('span').attr('class', 'notice-text').text((d) => d.text);
        notice
          .append('button')
          .attr('type', 'button')
          .attr('class', 'notice-dismiss')
          .attr('aria-label', 'Dismiss')
          .attr('title', 'Dismiss')
          .text('×')
          .on('click', (event: MouseEvent, d) => dispatch({ type: 'dismiss', id: d.id }, event));
        return notice;
      });
  };

  let drawn: readonly Notice[] | null = null;

  return {
    render(state) {
      const { notices } = state;
      if (notices === drawn) return;
      drawn = notices;
      draw(alerts, notices.filter((n) => n.kind === 'error'));
      draw(status, notices.filter((n) => n.kind !== 'error'));
      const live = new Set(notices.map((n) => n.id));
      for (const [id, timer] of timers) {
        if (!live.has(id)) {
          clearTimeout(timer);
          timers.delete(id);
        }
      }
      for (const notice of notices) {
        if (notice.kind === 'info' && !timers.has(notice.id)) {
          timers.set(notice.id, setTimeout(() => dispatch({ type: 'dismiss', id: notice.id }), INFO_MS));
        }
      }
    },
  };
}

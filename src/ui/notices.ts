import { select, type Selection } from 'd3-selection';
import type { Notice } from '../state/types';
import { createNoticeTimers } from './noticeTimers';
import type { Dispatch, View } from './view';
import { t } from '../i18n/catalog';

/**
 * The state's notices: errors in a role="alert" region, info and warnings in a polite role="status" region,
 * each with a Dismiss button. The regions exist from the start, so that screen readers announce additions.
 * Info notices leave by themselves (noticeTimers.ts); an error about a control goes when the control next succeeds
 * (state/controlCause.ts); warnings and other errors stay until dismissed.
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
  const timers = createNoticeTimers(root.node()!, (id) => dispatch({ type: 'notices/dismiss', id }));

  const draw = (region: Selection<HTMLDivElement, unknown, null, undefined>, notices: readonly Notice[]): void => {
    region
      .selectAll<HTMLDivElement, Notice>('div.notice')
      .data(notices, (d) => String(d.id))
      .join((enter) => {
        const notice = enter.append('div').attr('class', (d) => `notice notice-${d.kind}`).attr('data-kind', (d) => d.kind);
        notice.append('span').attr('class', 'notice-text').text((d) => d.text);
        notice
          .filter((d) => d.action === 'reload')
          .append('button')
          .attr('type', 'button')
          .attr('class', 'notice-action')
          .text(t('notice.reload'))
          .on('click', () => container.ownerDocument.defaultView?.location.reload());
        notice
          .append('button')
          .attr('type', 'button')
          .attr('class', 'notice-dismiss')
          .attr('aria-label', t('notices.dismiss'))
          .attr('title', t('notices.dismiss'))
          .text('×')
          .on('click', (event: MouseEvent, d) => dispatch({ type: 'notices/dismiss', id: d.id }, event));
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
      timers.track(notices.filter((n) => n.kind === 'info').map((n) => n.id));
    },
  };
}

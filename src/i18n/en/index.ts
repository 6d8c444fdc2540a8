import common from './common';
import exportCurve from './exportCurve';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...exportCurve,
};

export type MessageKey = keyof typeof en;

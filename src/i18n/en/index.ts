import common from './common';
import curvesIn from './curvesIn';
import video from './video';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...curvesIn,
  ...video,
};

export type MessageKey = keyof typeof en;

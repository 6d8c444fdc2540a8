import common from './common';
import element from './element';
import embed from './embed';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...element,
  ...embed,
};

export type MessageKey = keyof typeof en;

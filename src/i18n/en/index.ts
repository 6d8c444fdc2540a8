import common from './common';
import nonvisual from './nonvisual';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...nonvisual,
};

export type MessageKey = keyof typeof en;

import common from './common';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
};

export type MessageKey = keyof typeof en;

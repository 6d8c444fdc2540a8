import common from './common';
import schemes from './schemes';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...schemes,
};

export type MessageKey = keyof typeof en;

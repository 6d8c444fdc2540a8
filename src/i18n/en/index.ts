import common from './common';
import course from './course';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...course,
};

export type MessageKey = keyof typeof en;

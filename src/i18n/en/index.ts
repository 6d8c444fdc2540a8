import common from './common';
import course from './course';
import nonvisual from './nonvisual';
import element from './element';
import embed from './embed';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...course,
  ...nonvisual,
  ...element,
  ...embed,
};

export type MessageKey = keyof typeof en;

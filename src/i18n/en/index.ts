import common from './common';
import course from './course';
import exportCurve from './exportCurve';
import nonvisual from './nonvisual';
import element from './element';
import embed from './embed';
import curvesIn from './curvesIn';
import video from './video';
import schemes from './schemes';

/** The English catalog: the source of every key. Other locales translate it key for key. */
export const en = {
  ...common,
  ...course,
  ...exportCurve,
  ...nonvisual,
  ...element,
  ...embed,
  ...curvesIn,
  ...video,
  ...schemes,
};

export type MessageKey = keyof typeof en;

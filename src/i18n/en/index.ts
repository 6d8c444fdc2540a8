import common from './common';
import course from './course';
import exportCurve from './exportCurve';
import nonvisual from './nonvisual';
import element from './element';
import embed from './embed';
import curvesIn from './curvesIn';
import video from './video';
import schemes from './schemes';
import layout from './layout';
import notices from './notices';
import toolbar from './toolbar';
import modes from './modes';
import controls from './controls';
import charts from './charts';
import editor from './editor';
import designer from './designer';
import legend from './legend';
import files from './files';
import points from './points';
import shortcuts from './shortcuts';
import properties from './properties';
import teach from './teach';
import verdict from './verdict';
import reasons from './reasons';
import validation from './validation';
import errors from './errors';
import refusals from './refusals';
import changes from './changes';
import linkRefusals from './linkRefusals';
import layerWords from './layerWords';
import type late from '../late';

/**
 * The English catalog of the first download: the source of every key. Other locales translate it key for key.
 * The words of the lazy chunks' views are English too, in files of their own (../late.ts), added when they arrive.
 */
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
  ...layout,
  ...notices,
  ...toolbar,
  ...modes,
  ...controls,
  ...charts,
  ...editor,
  ...designer,
  ...legend,
  ...files,
  ...points,
  ...shortcuts,
  // A lazy view may be built before its chunk's English (../late.ts) is added: it is in the first download too.
  ...properties,
  ...teach,
  ...verdict,
  ...reasons,
  ...validation,
  ...errors,
  ...refusals,
  ...changes,
  ...linkRefusals,
  ...layerWords,
};

export type MessageKey = keyof typeof en | keyof typeof late;

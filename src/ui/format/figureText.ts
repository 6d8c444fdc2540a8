import { localText, t, type MessageKey } from '../../i18n/catalog';
import type { Figure } from '../../state/figures/figure';

/*
 * A paper's figure keeps its English (state/figures); each locale translates it under figure.<id>.title and
 * figure.<id>.caption (and figure.<id>.left / .right for the side captions), and the gallery keeps the English
 * one click away.
 */

export function figureTitle(figure: Figure): string {
  return localText(`figure.${figure.id}.title`, figure.title);
}

export function figureCaption(figure: Figure): string {
  return localText(`figure.${figure.id}.caption`, figure.caption);
}

/** What one panel of a left/right figure shows, as the side captions say it. */
export function sideCaptionText(id: string, side: 'left' | 'right', english: string): string {
  return localText(`figure.${id}.${side}`, english);
}

const PART_KEYS: Readonly<Record<string, MessageKey>> = {
  left: 'teach.gallery.part.left',
  right: 'teach.gallery.part.right',
  iterations: 'teach.gallery.part.iterations',
  masks: 'teach.gallery.part.masks',
  basis: 'teach.gallery.part.basis',
};

/** A figure part's name ("left", "iterations") in the page's language. */
export function partName(name: string): string {
  const key = PART_KEYS[name];
  return key === undefined ? name : t(key);
}

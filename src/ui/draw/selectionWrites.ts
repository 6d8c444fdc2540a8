import type { BaseType, Selection } from 'd3-selection';
import { setAttr, setText } from './domWrites';

/** What an element's attribute or text is drawn from: its datum and index; null removes an attribute. */
export type Value<D> = (datum: D, index: number) => string | number | null;

/** selection.attr(name, value), writing only to the elements whose attribute differs (see domWrites). */
export function diffAttr<E extends Element, D, P extends BaseType, PD>(
  selection: Selection<E, D, P, PD>,
  name: string,
  value: Value<D>,
): Selection<E, D, P, PD> {
  return selection.each(function (datum, index) {
    const v = value(datum, index);
    setAttr(this, name, v === null ? null : String(v));
  });
}

/** selection.text(value), writing only to the elements whose text differs. */
export function diffText<E extends Element, D, P extends BaseType, PD>(
  selection: Selection<E, D, P, PD>,
  value: Value<D>,
): Selection<E, D, P, PD> {
  return selection.each(function (datum, index) {
    setText(this, String(value(datum, index) ?? ''));
  });
}

import { select } from 'd3-selection';
import { MAX_IMPORTED_DRAWN } from '../../core/budgets';
import type { AppState } from '../../state/types';
import type { ImportedSubpath } from '../../state/points/importedPath';
import { setAttr } from '../draw/domWrites';
import type { EditorView } from '../editor/editor';
import { toScreen, type ViewTransform } from '../editor/viewTransform';
import type { View } from '../view';


/** The imported path's chosen subpath, dashed under the drawing, so a fit can be seen against it. */
export function createImportedLayer(editor: EditorView): View {
  const layer = select(editor.backLayer('imported')).attr('class', 'imported').attr('aria-hidden', 'true');
  const path = layer.append('path').attr('class', 'imported-curve').node()!;
  let shown: ImportedSubpath | null = null;

  function draw(t: ViewTransform): void {
    if (shown === null) {
      setAttr(path, 'd', '');
      return;
    }
    const { samples, closed } = shown;
    const count = samples.length / 2;
    const step = Math.max(1, Math.ceil(count / MAX_IMPORTED_DRAWN));
    const parts: string[] = [];
    for (let i = 0; i < count; i += step) {
      const [x, y] = toScreen(t, [samples[2 * i]!, samples[2 * i + 1]!]);
      parts.push(`${parts.length === 0 ? 'M' : 'L'}${x.toFixed(1)},${y.toFixed(1)}`);
    }
    if (!closed && (count - 1) % step !== 0) {
      const [x, y] = toScreen(t, [samples[2 * count - 2]!, samples[2 * count - 1]!]);
      parts.push(`L${x.toFixed(1)},${y.toFixed(1)}`);
    }
    setAttr(path, 'd', parts.join('') + (closed ? 'Z' : ''));
  }

  editor.onTransform((t) => draw(t));
  return {
    render(state: AppState) {
      const { imported } = state.designer;
      const next = imported === null ? null : imported.subpaths[imported.chosen] ?? null;
      if (next === shown) return;
      shown = next;
      draw(editor.transform());
    },
  };
}

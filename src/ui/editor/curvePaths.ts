import { limitExists } from '../../core/index';
import type { Selection } from 'd3-selection';
import type { AppState, Point } from '../../state/types';
import type { ErrorResult, FrameResult } from '../../worker/protocol';
import { setAttr } from '../draw/domWrites';
import { drawnUnjoined } from '../format/limitKind';
import { t } from '../../i18n/catalog';
import { dotsPath, polygonPath, polylinePath, polylinesPath } from './paths';

export interface CurvePaths {
  /** Redraws the paths whose inputs changed: the control polygon, the limit curve and the level polygons. */
  draw(next: AppState, frame: FrameResult | ErrorResult | null): void;
  /** The frame whose curve is drawn now (undefined before the first render). */
  frame(): FrameResult | null | undefined;
  setCurveHidden(hidden: boolean): void;
}

/** The editor's paths in the data group: level polygons under the control polygon, the limit curve on top. */
export function createCurvePaths(data: Selection<SVGGElement, unknown, null, undefined>): CurvePaths {
  const layerPath = (className: string) => data.append('path').attr('class', className).attr('vector-effect', 'non-scaling-stroke');
  const levels = layerPath('level');
  const polygon = layerPath('polygon');
  const curve = layerPath('curve').attr('role', 'img').attr('aria-label', t('editor.curve'));
  const [levelsNode, polygonNode, curveNode] = [levels.node()!, polygon.node()!, curve.node()!];
  // What the paths show now, so that a render rebuilds only the path strings whose inputs changed.
  let drawn: { points: readonly Point[] | null; closed: boolean; frame: FrameResult | null | undefined; showLevels: boolean } = {
    points: null, closed: false, frame: undefined, showLevels: false,
  };

  return {
    draw(next, frame) {
      const { points, closed } = next.design;
      const curveFrame = frame?.type === 'frame' ? frame : null;
      if (points !== drawn.points || closed !== drawn.closed) setAttr(polygonNode, 'd', polygonPath(points, closed));
      if (curveFrame !== drawn.frame || closed !== drawn.closed) {
        // A mask without a limit has control points and level polygons, but no curve to draw (limitExists); a limit
        // that is not continuous is drawn as its exact points: joining them would draw a curve that is not there.
        const exists = curveFrame !== null && limitExists(curveFrame.info);
        const unjoined = exists && drawnUnjoined(curveFrame.info);
        setAttr(curveNode, 'class', unjoined ? 'curve curve-dots' : 'curve');
        setAttr(curveNode, 'd', !exists ? '' : unjoined ? dotsPath(curveFrame.curve) : polylinePath(curveFrame.curve, closed));
      }
      if (curveFrame !== drawn.frame || closed !== drawn.closed || next.showLevels !== drawn.showLevels) {
        setAttr(levelsNode, 'd', next.showLevels && curveFrame !== null ? polylinesPath(curveFrame.levels, closed) : '');
      }
      drawn = { points, closed, frame: curveFrame, showLevels: next.showLevels };
    },
    frame: () => drawn.frame,
    setCurveHidden(hidden) {
      curve.attr('visibility', hidden ? 'hidden' : null);
    },
  };
}

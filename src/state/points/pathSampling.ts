/** Points along one piece of a path, from its start (left out) to its end (included), written into `out`. */
export type Sampler = (pieces: number, out: number[]) => void;

export function cubicSampler(x0: number, y0: number, c: readonly number[]): Sampler {
  const [x1, y1, x2, y2, x3, y3] = c as [number, number, number, number, number, number];
  return (pieces, out) => {
    for (let i = 1; i <= pieces; i++) {
      const t = i / pieces;
      const s = 1 - t;
      const a = s * s * s, b = 3 * s * s * t, d = 3 * s * t * t, e = t * t * t;
      out.push(a * x0 + b * x1 + d * x2 + e * x3, a * y0 + b * y1 + d * y2 + e * y3);
    }
  };
}

export function quadraticSampler(x0: number, y0: number, c: readonly number[]): Sampler {
  const [x1, y1, x2, y2] = c as [number, number, number, number];
  return (pieces, out) => {
    for (let i = 1; i <= pieces; i++) {
      const t = i / pieces;
      const s = 1 - t;
      out.push(s * s * x0 + 2 * s * t * x1 + t * t * x2, s * s * y0 + 2 * s * t * y1 + t * t * y2);
    }
  };
}

export function lineSampler(x0: number, y0: number, x1: number, y1: number): Sampler {
  return (pieces, out) => {
    for (let i = 1; i <= pieces; i++) out.push(x0 + ((x1 - x0) * i) / pieces, y0 + ((y1 - y0) * i) / pieces);
  };
}

/**
 * An elliptical arc from (x0, y0), by the endpoint-to-centre conversion of SVG 1.1 (F.6.5, with the radii
 * scaled up when too small, F.6.6), sampled exactly on the ellipse; `length` bounds its length.
 */
export function arcSampler(x0: number, y0: number, a: readonly number[]): { readonly sample: Sampler; readonly length: number } {
  const [rxIn, ryIn, degrees, large, sweep, x1, y1] = a as [number, number, number, number, number, number, number];
  let rx = Math.abs(rxIn);
  let ry = Math.abs(ryIn);
  if (rx === 0 || ry === 0 || (x0 === x1 && y0 === y1)) return { sample: lineSampler(x0, y0, x1, y1), length: Math.hypot(x1 - x0, y1 - y0) };
  const phi = (degrees * Math.PI) / 180;
  const cos = Math.cos(phi), sin = Math.sin(phi);
  const dx = (x0 - x1) / 2, dy = (y0 - y1) / 2;
  const xp = cos * dx + sin * dy;
  const yp = -sin * dx + cos * dy;
  const grow = (xp * xp) / (rx * rx) + (yp * yp) / (ry * ry);
  if (grow > 1) {
    rx *= Math.sqrt(grow);
    ry *= Math.sqrt(grow);
  }
  const num = rx * rx * ry * ry - rx * rx * yp * yp - ry * ry * xp * xp;
  const den = rx * rx * yp * yp + ry * ry * xp * xp;
  let root = Math.sqrt(Math.max(0, num / den));
  if ((large !== 0) === (sweep !== 0)) root = -root;
  const cxp = (root * rx * yp) / ry;
  const cyp = (-root * ry * xp) / rx;
  const cx = cos * cxp - sin * cyp + (x0 + x1) / 2;
  const cy = sin * cxp + cos * cyp + (y0 + y1) / 2;
  const angle = (ux: number, uy: number, vx: number, vy: number) => Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  const theta = angle(1, 0, (xp - cxp) / rx, (yp - cyp) / ry);
  let delta = angle((xp - cxp) / rx, (yp - cyp) / ry, (-xp - cxp) / rx, (-yp - cyp) / ry);
  if (sweep === 0 && delta > 0) delta -= 2 * Math.PI;
  if (sweep !== 0 && delta < 0) delta += 2 * Math.PI;
  const sample: Sampler = (pieces, out) => {
    for (let i = 1; i < pieces; i++) {
      const t = theta + (delta * i) / pieces;
      const ex = rx * Math.cos(t), ey = ry * Math.sin(t);
      out.push(cos * ex - sin * ey + cx, sin * ex + cos * ey + cy);
    }
    // The end exactly where the path says, not where rounding puts it.
    out.push(x1, y1);
  };
  return { sample, length: Math.max(rx, ry) * Math.abs(delta) };
}

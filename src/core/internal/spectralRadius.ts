import type { Matrix } from './linalg';

const MAX_ITERATIONS = 60;

/**
 * The largest |λ| over the eigenvalues of a small real square matrix, complex ones included: reduction to
 * Hessenberg form by stabilised elimination, then the Francis double-shift QR iteration (EISPACK's hqr).
 * Returns NaN when the iteration does not settle, which the callers treat as "no bound from this matrix".
 */
export function spectralRadius(A: Matrix): number {
  const n = A.length;
  if (n === 0) return 0;
  const a = A.map((row) => Float64Array.from(row));
  toHessenberg(a);
  let radius = 0;
  const found = hessenbergEigenvalues(a, (re, im) => (radius = Math.max(radius, Math.hypot(re, im))));
  return found ? radius : Number.NaN;
}

/** All eigenvalues of a small real square matrix as [re, im] pairs, or null when the QR iteration does not settle. */
export function eigenvalues(A: Matrix): [number, number][] | null {
  const a = A.map((row) => Float64Array.from(row));
  toHessenberg(a);
  const values: [number, number][] = [];
  return a.length === 0 || hessenbergEigenvalues(a, (re, im) => values.push([re, im])) ? values : null;
}

/** Gaussian similarity with row pivoting (elmhes); entries below the subdiagonal are cleared afterwards. */
function toHessenberg(a: Float64Array[]): void {
  const n = a.length;
  for (let m = 1; m < n - 1; m++) {
    let x = 0;
    let pivot = m;
    for (let j = m; j < n; j++) {
      if (Math.abs(a[j]![m - 1]!) > Math.abs(x)) {
        x = a[j]![m - 1]!;
        pivot = j;
      }
    }
    if (pivot !== m) {
      [a[pivot], a[m]] = [a[m]!, a[pivot]!];
      for (const row of a) [row[pivot], row[m]] = [row[m]!, row[pivot]!];
    }
    if (x === 0) continue;
    for (let i = m + 1; i < n; i++) {
      const y = a[i]![m - 1]! / x;
      if (y === 0) continue;
      a[i]![m - 1] = 0;
      for (let j = m; j < n; j++) a[i]![j]! -= y * a[m]![j]!;
      for (let j = 0; j < n; j++) a[j]![m]! += y * a[j]![i]!;
    }
  }
  for (let i = 2; i < n; i++) for (let j = 0; j < i - 1; j++) a[i]![j] = 0;
}

/** Calls `emit(re, im)` for each eigenvalue of the upper Hessenberg matrix a (destroyed); false if QR fails to converge. */
function hessenbergEigenvalues(a: Float64Array[], emit: (re: number, im: number) => void): boolean {
  let nn = a.length - 1;
  let anorm = 0;
  for (let i = 0; i <= nn; i++) for (let j = Math.max(i - 1, 0); j <= nn; j++) anorm += Math.abs(a[i]![j]!);
  let t = 0;
  let p = 0, q = 0, r = 0, x: number, y: number, z: number, w: number, s: number;
  while (nn >= 0) {
    let its = 0;
    let l: number;
    do {
      for (l = nn; l >= 1; l--) {
        s = Math.abs(a[l - 1]![l - 1]!) + Math.abs(a[l]![l]!);
        if (s === 0) s = anorm;
        if (Math.abs(a[l]![l - 1]!) + s === s) {
          a[l]![l - 1] = 0;
          break;
        }
      }
      x = a[nn]![nn]!;
      if (l === nn) {
        emit(x + t, 0);
        nn--;
      } else {
        y = a[nn - 1]![nn - 1]!;
        w = a[nn]![nn - 1]! * a[nn - 1]![nn]!;
        if (l === nn - 1) {
          p = 0.5 * (y - x);
          q = p * p + w;
          z = Math.sqrt(Math.abs(q));
          x += t;
          if (q >= 0) {
            z = p + (p >= 0 ? z : -z);
            emit(x + z, 0);
            emit(z !== 0 ? x - w / z : x + z, 0);
          } else {
            emit(x + p, z);
            emit(x + p, -z);
          }
          nn -= 2;
        } else {
          if (its === MAX_ITERATIONS) return false;
          if (its === 10 || its === 20) {
            t += x;
            for (let i = 0; i <= nn; i++) a[i]![i]! -= x;
            s = Math.abs(a[nn]![nn - 1]!) + Math.abs(a[nn - 1]![nn - 2]!);
            y = x = 0.75 * s;
            w = -0.4375 * s * s;
          }
          its++;
          let m: number;
          for (m = nn - 2; m >= l; m--) {
            z = a[m]![m]!;
            r = x - z;
            s = y - z;
            p = (r * s - w) / a[m + 1]![m]! + a[m]![m + 1]!;
            q = a[m + 1]![m + 1]! - z - r - s;
            r = a[m + 2]![m + 1]!;
            s = Math.abs(p) + Math.abs(q) + Math.abs(r);
            p /= s;
            q /= s;
            r /= s;
            if (m === l) break;
            const u = Math.abs(a[m]![m - 1]!) * (Math.abs(q) + Math.abs(r));
            const v = Math.abs(p) * (Math.abs(a[m - 1]![m - 1]!) + Math.abs(z) + Math.abs(a[m + 1]![m + 1]!));
            if (u + v === v) break;
          }
          for (let i = m + 2; i <= nn; i++) {
            a[i]![i - 2] = 0;
            if (i !== m + 2) a[i]![i - 3] = 0;
          }
          for (let k = m; k <= nn - 1; k++) {
            if (k !== m) {
              p = a[k]![k - 1]!;
              q = a[k + 1]![k - 1]!;
              r = k !== nn - 1 ? a[k + 2]![k - 1]! : 0;
              x = Math.abs(p) + Math.abs(q) + Math.abs(r);
              if (x !== 0) {
                p /= x;
                q /= x;
                r /= x;
              }
            }
            const norm = Math.sqrt(p * p + q * q + r * r);
            s = p >= 0 ? norm : -norm;
            if (s === 0) continue;
            if (k === m) {
              if (l !== m) a[k]![k - 1] = -a[k]![k - 1]!;
            } else a[k]![k - 1] = -s * x;
            p += s;
            x = p / s;
            y = q / s;
            z = r / s;
            q /= p;
            r /= p;
            for (let j = k; j <= nn; j++) {
              p = a[k]![j]! + q * a[k + 1]![j]!;
              if (k !== nn - 1) {
                p += r * a[k + 2]![j]!;
                a[k + 2]![j]! -= p * z;
              }
              a[k + 1]![j]! -= p * y;
              a[k]![j]! -= p * x;
            }
            const last = Math.min(nn, k + 3);
            for (let i = l; i <= last; i++) {
              p = x * a[i]![k]! + y * a[i]![k + 1]!;
              if (k !== nn - 1) {
                p += z * a[i]![k + 2]!;
                a[i]![k + 2]! -= p * r;
              }
              a[i]![k + 1]! -= p * q;
              a[i]![k]! -= p;
            }
          }
        }
      }
    } while (l < nn - 1);
  }
  return true;
}

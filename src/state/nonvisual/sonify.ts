import type { CurveFacts } from './curveFacts';
import { parameterAt, type CurveSamples } from './curveSamples';
import { MAX_GLIDE } from '../../core/budgets';

/** One point of the gliding tone: at `at` seconds from the start it has this frequency (Hz) and stereo pan (−1 … 1). */
export interface GlidePoint {
  readonly at: number;
  readonly frequency: number;
  readonly pan: number;
}

/** A short sound over the glide: a span's tick, an inflection, a point of largest curvature, or one mask coefficient. */
export interface Note {
  readonly kind: 'tick' | 'inflection' | 'peak' | 'coefficient';
  readonly at: number;
  readonly duration: number;
  readonly frequency: number;
  readonly pan: number;
}

/** A stretch of noise laid over the glide (φ < 0 there). */
export interface NoiseSpan {
  readonly at: number;
  readonly duration: number;
}

/** An audio trace, in seconds from its start: what the player schedules, nothing more. */
export interface Trace {
  readonly duration: number;
  readonly glide: readonly GlidePoint[];
  readonly notes: readonly Note[];
  readonly noise: readonly NoiseSpan[];
}

/** The pitch range: two octaves up from A3, so the lowest point of the curve is 220 Hz and the highest 880 Hz. */
export const LOW_HZ = 220;
export const OCTAVES = 2;
/** A trace at speed 1 lasts this long; speed s makes it last TRACE_SECONDS / s. */
export const TRACE_SECONDS = 4;
const TICK = { frequency: 2000, duration: 0.03 };
const INFLECTION = { frequency: 1320, duration: 0.12 };
const PEAK = { frequency: 1760, duration: 0.08 };
const COEFFICIENT_SECONDS = 0.3;

/** The frequency of u ∈ [0, 1] on the pitch range (exponential: equal steps of u are equal musical intervals). */
export const pitchOf = (u: number): number => LOW_HZ * 2 ** (OCTAVES * Math.min(1, Math.max(0, u)));
/** The pan of u ∈ [0, 1]: −1 full left … 1 full right. */
export const panOf = (u: number): number => Math.min(1, Math.max(-1, 2 * u - 1));

const share = (value: number, low: number, high: number): number => (high > low ? (value - low) / (high - low) : 0.5);

/** Which of count samples to glide through: all, or an even stride keeping the last. */
function strided(count: number): number[] {
  const stride = Math.max(1, Math.ceil(count / MAX_GLIDE));
  const indices: number[] = [];
  for (let i = 0; i < count; i += stride) indices.push(i);
  if (indices[indices.length - 1] !== count - 1) indices.push(count - 1);
  return indices;
}

/**
 * The curve as sound, over `seconds`: along t, pitch follows y and pan follows x (both over the bounding box); a
 * tick at the start of each span between control points (each whole t), a note at each inflection and a higher one
 * at each arc's point of largest curvature.
 */
export function curveTrace(samples: CurveSamples, facts: CurveFacts, seconds = TRACE_SECONDS): Trace {
  const { points, count } = samples;
  const { box } = facts;
  const last = Math.max(1, count - 1);
  const timeOf = (i: number): number => (seconds * i) / last;
  const at = (i: number) => ({
    frequency: pitchOf(share(points[2 * i + 1]!, box.minY, box.maxY)),
    pan: panOf(share(points[2 * i]!, box.minX, box.maxX)),
  });
  const glide = strided(count).map((i) => ({ at: timeOf(i), ...at(i) }));
  const notes: Note[] = [];
  for (let i = 0; i < count; i++) {
    const t = parameterAt(samples, i);
    if (i > 0 && Math.floor(t + 1e-9) !== Math.floor(parameterAt(samples, i - 1) + 1e-9)) notes.push({ kind: 'tick', at: timeOf(i), ...TICK, pan: at(i).pan });
  }
  for (const i of facts.inflections) notes.push({ kind: 'inflection', at: timeOf(i), ...INFLECTION, pan: at(i).pan });
  for (const arc of facts.arcs) if (arc.peak !== null) notes.push({ kind: 'peak', at: timeOf(arc.peak), ...PEAK, pan: at(arc.peak).pan });
  notes.sort((a, b) => a.at - b.at);
  return { duration: seconds, glide, notes, noise: [] };
}

/** φ as sound: pitch follows φ(x) (from min(φ, 0) to its maximum), pan follows x, with noise where φ < 0. */
export function phiTrace(x: ArrayLike<number>, y: ArrayLike<number>, seconds = TRACE_SECONDS): Trace {
  const count = Math.min(x.length, y.length);
  if (count < 2) return { duration: 0, glide: [], notes: [], noise: [] };
  let [low, high] = [0, -Infinity];
  for (let i = 0; i < count; i++) [low, high] = [Math.min(low, y[i]!), Math.max(high, y[i]!)];
  const [left, right] = [x[0]!, x[count - 1]!];
  const timeOf = (i: number): number => (seconds * (x[i]! - left)) / (right - left || 1);
  const glide = strided(count).map((i) => ({ at: timeOf(i), frequency: pitchOf(share(y[i]!, low, high)), pan: panOf(share(x[i]!, left, right)) }));
  const noise: NoiseSpan[] = [];
  for (let i = 0; i < count; i++) {
    if (!(y[i]! < 0)) continue;
    let j = i;
    while (j + 1 < count && y[j + 1]! < 0) j++;
    // The span reaches the neighbouring samples: φ is below zero between them, not only at them.
    const [a, b] = [timeOf(Math.max(0, i - 1)), timeOf(Math.min(count - 1, j + 1))];
    noise.push({ at: a, duration: b - a });
    i = j;
  }
  return { duration: seconds, glide, notes: [], noise };
}

/** The mask as a sequence of tones, a_0 first: pitch follows the value (from min(a, 0) to the largest), pan follows k. */
export function maskTrace(mask: ArrayLike<number>, speed = 1): Trace {
  const K = mask.length;
  let [low, high] = [0, -Infinity];
  for (let k = 0; k < K; k++) [low, high] = [Math.min(low, mask[k]!), Math.max(high, mask[k]!)];
  const step = COEFFICIENT_SECONDS / speed;
  const notes: Note[] = Array.from(mask, (value, k) => ({
    kind: 'coefficient' as const,
    at: k * step,
    duration: step * 0.8,
    frequency: pitchOf(share(value, low, high)),
    pan: panOf(K > 1 ? k / (K - 1) : 0.5),
  }));
  return { duration: K * step, glide: [], notes, noise: [] };
}

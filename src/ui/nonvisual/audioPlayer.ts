import type { Note, Trace } from '../../state/nonvisual/sonify';

/** The part of the Web Audio API the player uses: a real AudioContext, or a test's recording fake. */
export type AudioLike = Pick<BaseAudioContext, 'currentTime' | 'destination' | 'sampleRate' | 'createOscillator' | 'createGain' | 'createBuffer' | 'createBufferSource'> &
  Partial<Pick<BaseAudioContext, 'createStereoPanner'>>;

export interface Playback {
  /** Silences everything scheduled, at once. */
  stop(): void;
}

/** A short start lead, so that the first ramp is not scheduled in the past. */
const LEAD = 0.05;
const GLIDE_GAIN = 0.25;
const NOISE_GAIN = 0.12;
const WAVES: Record<Note['kind'], OscillatorType> = { tick: 'square', inflection: 'triangle', peak: 'sawtooth', coefficient: 'sine' };
const NOTE_GAINS: Record<Note['kind'], number> = { tick: 0.05, inflection: 0.3, peak: 0.15, coefficient: 0.3 };

/** A panner at `pan` (or nothing, where the context has none), between source and master. */
function panned(context: AudioLike, master: AudioNode, pan: number): { input: AudioNode; panner: StereoPannerNode | null } {
  const panner = context.createStereoPanner?.() ?? null;
  if (panner === null) return { input: master, panner };
  panner.pan.setValueAtTime(pan, context.currentTime);
  panner.connect(master);
  return { input: panner, panner };
}

/** An envelope from 0 to `peak` and back, so that no sound starts or ends with a click. */
function envelope(context: AudioLike, peak: number, start: number, end: number): GainNode {
  const gain = context.createGain();
  const edge = Math.min(0.02, (end - start) / 4);
  gain.gain.setValueAtTime(0, start);
  gain.gain.linearRampToValueAtTime(peak, start + edge);
  gain.gain.setValueAtTime(peak, end - edge);
  gain.gain.linearRampToValueAtTime(0, end);
  return gain;
}

/**
 * Schedules a trace on `context` at `volume` (0 … 1): the glide as one sine whose frequency and pan ramp from point to
 * point, each note as a short tone of its own wave, and each noise span as looped white noise.
 */
export function playTrace(context: AudioLike, trace: Trace, volume: number): Playback {
  const start = context.currentTime + LEAD;
  const master = context.createGain();
  master.gain.setValueAtTime(Math.min(1, Math.max(0, volume)), start);
  master.connect(context.destination);
  const sources: AudioScheduledSourceNode[] = [];

  const [head, ...rest] = trace.glide;
  if (head !== undefined) {
    const end = start + (rest[rest.length - 1]?.at ?? head.at) + 0.05;
    const { input, panner } = panned(context, master, head.pan);
    const gain = envelope(context, GLIDE_GAIN, start + head.at, end);
    gain.connect(input);
    const oscillator = context.createOscillator();
    oscillator.type = 'sine';
    oscillator.frequency.setValueAtTime(head.frequency, start + head.at);
    for (const point of rest) {
      oscillator.frequency.linearRampToValueAtTime(point.frequency, start + point.at);
      panner?.pan.linearRampToValueAtTime(point.pan, start + point.at);
    }
    oscillator.connect(gain);
    oscillator.start(start + head.at);
    oscillator.stop(end);
    sources.push(oscillator);
  }

  for (const note of trace.notes) {
    const [from, to] = [start + note.at, start + note.at + note.duration];
    const { input } = panned(context, master, note.pan);
    const gain = envelope(context, NOTE_GAINS[note.kind], from, to);
    gain.connect(input);
    const oscillator = context.createOscillator();
    oscillator.type = WAVES[note.kind];
    oscillator.frequency.setValueAtTime(note.frequency, from);
    oscillator.connect(gain);
    oscillator.start(from);
    oscillator.stop(to);
    sources.push(oscillator);
  }

  if (trace.noise.length > 0) {
    const buffer = context.createBuffer(1, context.sampleRate, context.sampleRate);
    const samples = buffer.getChannelData(0);
    // A fixed pseudo-random sequence: the same texture every time, and no Math.random in what is heard.
    let seed = 12345;
    for (let i = 0; i < samples.length; i++) {
      seed = (seed * 1103515245 + 12345) >>> 0;
      samples[i] = seed / 2 ** 31 - 1;
    }
    for (const span of trace.noise) {
      const [from, to] = [start + span.at, start + span.at + Math.max(0.05, span.duration)];
      const gain = envelope(context, NOISE_GAIN, from, to);
      gain.connect(master);
      const source = context.createBufferSource();
      source.buffer = buffer;
      source.loop = true;
      source.connect(gain);
      source.start(from);
      source.stop(to);
      sources.push(source);
    }
  }

  return {
    stop() {
      for (const source of sources) {
        try {
          source.stop();
        } catch {
          // Already stopped.
        }
      }
      master.disconnect();
    },
  };
}

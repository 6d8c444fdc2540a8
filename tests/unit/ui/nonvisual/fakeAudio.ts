/** What a recording AudioContext was asked to do: each source's wave, start and stop, and every value scheduled on a param. */
export interface Scheduled {
  readonly node: string;
  readonly param: string;
  readonly method: string;
  readonly value: number;
  readonly time: number;
}

class FakeParam {
  value = 0;
  constructor(private readonly log: Scheduled[], private readonly node: string, private readonly param: string) {}
  private record(method: string, value: number, time: number): this {
    this.log.push({ node: this.node, param: this.param, method, value, time });
    return this;
  }
  setValueAtTime(value: number, time: number) { return this.record('set', value, time); }
  linearRampToValueAtTime(value: number, time: number) { return this.record('ramp', value, time); }
}

class FakeNode {
  readonly connections: FakeNode[] = [];
  disconnected = false;
  connect(target: FakeNode) { this.connections.push(target); return target; }
  disconnect() { this.disconnected = true; }
}

/** A stand-in for AudioContext that plays nothing and records what was scheduled, in the order it was. */
export class FakeAudioContext {
  currentTime = 10;
  readonly sampleRate = 8000;
  readonly destination = new FakeNode();
  readonly log: Scheduled[] = [];
  readonly sources: { type: string; starts: number[]; stops: (number | undefined)[] }[] = [];
  createGain() {
    return Object.assign(new FakeNode(), { gain: new FakeParam(this.log, 'gain', 'gain') });
  }
  createStereoPanner() {
    return Object.assign(new FakeNode(), { pan: new FakeParam(this.log, 'panner', 'pan') });
  }
  createOscillator() {
    const record = { type: 'sine', starts: [] as number[], stops: [] as (number | undefined)[] };
    this.sources.push(record);
    const node = Object.assign(new FakeNode(), {
      frequency: new FakeParam(this.log, 'oscillator', 'frequency'),
      start: (time: number) => record.starts.push(time),
      stop: (time?: number) => record.stops.push(time),
    });
    return Object.defineProperty(node, 'type', { get: () => record.type, set: (type: string) => (record.type = type) });
  }
  createBuffer(_channels: number, length: number) {
    const data = new Float32Array(length);
    return { getChannelData: () => data };
  }
  createBufferSource() {
    const record = { type: 'noise', starts: [] as number[], stops: [] as (number | undefined)[] };
    this.sources.push(record);
    return Object.assign(new FakeNode(), { buffer: null, loop: false, start: (time: number) => record.starts.push(time), stop: (time?: number) => record.stops.push(time) });
  }
  /** The frequencies scheduled on the oscillators, in order. */
  frequencies(): number[] {
    return this.log.filter((s) => s.param === 'frequency').map((s) => s.value);
  }
  pans(): number[] {
    return this.log.filter((s) => s.param === 'pan').map((s) => s.value);
  }
}
